package org.robolanes.studio.model;

import java.util.List;
import java.util.Map;
import java.util.Set;

import org.eclipse.glsp.graph.GEdge;
import org.eclipse.glsp.graph.GGraph;
import org.eclipse.glsp.graph.GNode;
import org.eclipse.glsp.graph.GPoint;
import org.eclipse.glsp.graph.builder.impl.GEdgeBuilder;
import org.eclipse.glsp.graph.builder.impl.GGraphBuilder;
import org.eclipse.glsp.graph.builder.impl.GLabelBuilder;
import org.eclipse.glsp.graph.builder.impl.GNodeBuilder;
import org.eclipse.glsp.graph.util.GraphUtil;
import org.eclipse.glsp.server.features.core.model.GModelFactory;
import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.analysis.ConcurrencyAnalysis;
import org.robolanes.analysis.Labels;
import org.robolanes.studio.layout.ActionBox;
import org.robolanes.studio.layout.LaneLayout;
import org.robolanes.studio.layout.LaneLayout.Box;
import org.robolanes.studio.layout.LaneLayout.Lane;
import org.robolanes.studio.layout.VariableGrid;
import org.robolanes.studio.utils.LanesModelTypes;

import com.google.inject.Inject;

/**
 * Builds the diagram of the open sequence: a variables panel on top, one lane per resource of the
 * robot class (an empty lane lists what it offers), the actions inside their lanes, the
 * dependencies as arrows. Positions come from {@link LaneLayout} and {@link ActionBox}, the same
 * code {@code robolanes render} uses; labels are placed at their baselines, so the browser draws
 * the diagram as it arrives.
 */
public class LanesGModelFactory implements GModelFactory {

	public static final double VARIABLES_LINE = 18;

	@Inject
	private LanesModelState state;

	@Override
	public void createGModel() {
		Sequence sequence = state.document().sequence();
		GGraph graph = new GGraphBuilder().id("lanes").build();
		state.clearIndex();
		if (sequence != null) {
			graph.getChildren().add(variablesPanel(sequence));
			LaneLayout.Result layout = layout(sequence);
			Set<Action> inConflict = new ConcurrencyAnalysis().analyse(sequence).actionsInConflict();
			for (Lane lane : layout.lanes()) {
				graph.getChildren().add(lane(lane, layout.actions(), inConflict));
			}
			for (LaneLayout.Arrow arrow : layout.arrows()) {
				GEdge edge = dependency(arrow);
				state.indexDependency(edge.getId(), arrow.from(), arrow.to());
				graph.getChildren().add(edge);
			}
		}
		state.updateRoot(graph);
	}

	private static LaneLayout.Result layout(Sequence sequence) {
		double top = 30 + Math.max(VARIABLES_LINE, variableGrid(sequence).height()) + 12;
		return LaneLayout.layout(sequence, ActionBox::size, top);
	}

	private static VariableGrid variableGrid(Sequence sequence) {
		return VariableGrid.of(sequence.getVariables().stream().map(Labels::variable).toList(), 12, VARIABLES_LINE);
	}

	/** The variables above the lanes, in columns ({@link VariableGrid}), under a title. */
	private static GNode variablesPanel(Sequence sequence) {
		GNodeBuilder panel = new GNodeBuilder(LanesModelTypes.VARIABLES).id("variables").position(0, 0)
				.add(new GLabelBuilder(LanesModelTypes.VARIABLES_TITLE).id("variables_title").position(10, 19)
						.text("sequence " + sequence.getName() + " — variables").build());
		List<Variable> variables = sequence.getVariables();
		if (variables.isEmpty()) {
			panel.add(new GLabelBuilder(LanesModelTypes.VARIABLE).id("variables_none").position(10, 37).text("(none)").build());
		}
		VariableGrid grid = variableGrid(sequence);
		for (int i = 0; i < variables.size(); i++) {
			double[] at = grid.positions().get(i);
			panel.add(new GLabelBuilder(LanesModelTypes.VARIABLE).id("variable_" + variables.get(i).getName()).position(10 + at[0], 37 + at[1])
					.text(Labels.variable(variables.get(i))).build());
		}
		double titleWidth = (sequence.getName() == null ? 0 : sequence.getName().length() + 22) * 7.5;
		return panel.size(Math.max(grid.width(), titleWidth) + 24, 30 + Math.max(VARIABLES_LINE, grid.height()) + 4).build();
	}

	private GNode lane(Lane lane, Map<Action, Box> boxes, Set<Action> inConflict) {
		String resource = lane.resource() == null ? "unknown" : lane.resource().getName();
		Box band = lane.box();
		GNodeBuilder node = new GNodeBuilder(LanesModelTypes.LANE).id(LanesModelTypes.laneId(resource)).position(band.x(), band.y())
				.size(band.width(), band.height()).addArgument("resource", resource).addArgument("name", lane.name()).addCssClass("lane");
		if (lane.actions().isEmpty() && lane.resource() != null) {
			String offers = "offers " + String.join(", ", lane.resource().getActions().stream().map(Labels::signature).toList());
			node.add(new GLabelBuilder(LanesModelTypes.LANE_OFFERS).id(LanesModelTypes.laneId(resource) + "_offers").text(offers)
					.position(LaneLayout.HEADER_WIDTH + 16, band.height() / 2 + 4).build());
		}
		for (Action action : lane.actions()) {
			Box box = boxes.get(action);
			String id = LanesModelTypes.actionId(action.getName());
			state.indexAction(id, action);
			GNodeBuilder actionNode = new GNodeBuilder(LanesModelTypes.ACTION).id(id).position(box.x(), box.y() - band.y())
					.size(box.width(), box.height()).addArgument("definition", Labels.qualifiedDefinition(action)).addCssClass("action")
					.add(new GLabelBuilder(LanesModelTypes.ACTION_NAME).id(id + "_name").text(String.valueOf(action.getName()))
							.position(ActionBox.PADDING, ActionBox.NAME_BASELINE).build())
					.add(new GLabelBuilder(LanesModelTypes.ACTION_CALL).id(id + "_call").text(Labels.call(action))
							.position(ActionBox.PADDING, ActionBox.CALL_BASELINE).build());
			if (inConflict.contains(action)) {
				actionNode.addCssClass("conflict");
			}
			node.add(actionNode.build());
		}
		return node.build();
	}

	private static GEdge dependency(LaneLayout.Arrow arrow) {
		List<GPoint> bends = arrow.points().subList(1, arrow.points().size() - 1).stream().map(p -> GraphUtil.point(p[0], p[1])).toList();
		return new GEdgeBuilder(LanesModelTypes.DEPENDENCY).id(LanesModelTypes.dependencyId(arrow.from().getName(), arrow.to().getName()))
				.sourceId(LanesModelTypes.actionId(arrow.from().getName())).targetId(LanesModelTypes.actionId(arrow.to().getName()))
				.addRoutingPoints(bends).build();
	}
}
