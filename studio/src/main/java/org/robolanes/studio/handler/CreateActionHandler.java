package org.robolanes.studio.handler;

import java.util.List;
import java.util.Optional;

import org.eclipse.emf.common.command.Command;
import org.eclipse.glsp.graph.GModelElement;
import org.eclipse.glsp.graph.GNode;
import org.eclipse.glsp.server.operations.CreateNodeOperation;
import org.eclipse.glsp.server.operations.CreateOperationHandler;
import org.eclipse.glsp.server.operations.Operation;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.ResourceComponent;
import org.robolanes.RobolanesFactory;
import org.robolanes.Sequence;
import org.robolanes.edit.SequenceNames;
import org.robolanes.edit.Values;
import org.robolanes.studio.utils.LanesModelTypes;

/**
 * Drops an action from the palette into a lane. Only the lane of the action's own resource takes it;
 * it gets a fresh name, every parameter bound (to a variable of the right type if there is one), and
 * comes after the lane's last action left of where it was dropped, so that the lane stays ordered.
 */
public class CreateActionHandler extends SequenceEditHandler<CreateNodeOperation> implements CreateOperationHandler<CreateNodeOperation> {

	@Override
	public List<String> getHandledElementTypeIds() {
		return List.of(LanesModelTypes.ACTION);
	}

	@Override
	public String getLabel() {
		return "Action";
	}

	@Override
	public boolean handles(Operation operation) {
		return operation instanceof CreateNodeOperation create && create.getElementTypeId() != null
				&& create.getElementTypeId().startsWith(LanesModelTypes.ACTION + ":");
	}

	@Override
	public Optional<Command> createCommand(CreateNodeOperation operation) {
		String qualified = operation.getElementTypeId().substring(LanesModelTypes.ACTION.length() + 1);
		Optional<GNode> lane = laneOf(operation.getContainerId());
		Sequence sequence = state.document().sequence();
		ActionDefinition definition = definition(sequence, qualified);
		if (lane.isEmpty() || definition == null || !definition.getResource().getName().equals(lane.get().getArgs().get("resource"))) {
			return doNothing();
		}
		Optional<Action> predecessor = operation.getLocation().flatMap(point -> lastActionLeftOf(lane.get(), point.getX()));
		return edit("Create " + qualified, model -> {
			Action action = RobolanesFactory.eINSTANCE.createAction();
			action.setName(SequenceNames.fresh(definition.getName(), model));
			action.setDefinition(definition);
			Values.bindEveryParameter(action, model);
			predecessor.ifPresent(action.getAfter()::add);
			model.getActions().add(action);
		});
	}

	private Optional<GNode> laneOf(String containerId) {
		Optional<GModelElement> element = containerId == null ? Optional.empty() : state.getIndex().get(containerId);
		while (element.isPresent() && !LanesModelTypes.LANE.equals(element.get().getType())) {
			element = Optional.ofNullable(element.get().getParent());
		}
		return element.map(GNode.class::cast);
	}

	private static ActionDefinition definition(Sequence sequence, String qualified) {
		if (sequence == null || sequence.getRobotClass() == null) {
			return null;
		}
		for (ResourceComponent resource : sequence.getRobotClass().getResources()) {
			for (ActionDefinition definition : resource.getActions()) {
				if ((resource.getName() + "." + definition.getName()).equals(qualified)) {
					return definition;
				}
			}
		}
		return null;
	}

	/** The lane's action whose right edge is nearest left of {@code x} (diagram coordinates). */
	private Optional<Action> lastActionLeftOf(GNode lane, double x) {
		Action best = null;
		double bestRight = Double.NEGATIVE_INFINITY;
		for (GModelElement child : lane.getChildren()) {
			if (child instanceof GNode node && LanesModelTypes.ACTION.equals(node.getType())) {
				double right = lane.getPosition().getX() + node.getPosition().getX() + node.getSize().getWidth();
				if (right < x && right > bestRight) {
					bestRight = right;
					best = state.action(node.getId()).orElse(null);
				}
			}
		}
		return Optional.ofNullable(best);
	}
}
