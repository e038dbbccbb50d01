package org.robolanes.render;

import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.stream.Collectors;

import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.analysis.ConcurrencyAnalysis;
import org.robolanes.analysis.timing.ActionDurations;
import org.robolanes.edit.Labels;
import org.robolanes.render.layout.ActionBox;
import org.robolanes.render.layout.LaneLayout.Box;
import org.robolanes.render.layout.LaneLayout.Lane;
import org.robolanes.render.layout.LaneLayout;
import org.robolanes.render.layout.VariableGrid;

/**
 * The lane picture of a sequence as a static SVG, with the editor's layout: {@link LaneLayout},
 * with text sizes estimated instead of measured. Actions in a cycle, a forbidden overlap or a data
 * race are outlined in red, as in the editor.
 */
public final class LaneSvg {

	private static final double VARIABLE_LINE = 16;

	private LaneSvg() {
	}

	public static String render(Sequence sequence) {
		List<Variable> variables = sequence.getVariables();
		VariableGrid grid = VariableGrid.of(variables.stream().map(Labels::variable).toList(), 12, VARIABLE_LINE);
		double header = 34 + (variables.isEmpty() ? 0 : 18 + grid.height());
		LaneLayout.Result layout = LaneLayout.layout(sequence, ActionBox::size, header);
		Set<Action> inConflict = new ConcurrencyAnalysis().analyse(sequence).actionsInConflict();
		double width = Math.max(layout.width(), 40 + grid.width());
		double height = layout.height() + 10;
		StringBuilder svg = new StringBuilder();
		svg.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\""
				+ " font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">%n", width, height, width, height));
		svg.append("  <title>").append(escape("Sequence " + sequence.getName())).append("</title>\n");
		svg.append("  <defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"8\" markerHeight=\"8\" orient=\"auto\">"
				+ "<path d=\"M0,0 L10,5 L0,10 z\" fill=\"#5d6b7a\"/></marker></defs>\n");
		svg.append("  <rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n");
		String repeat = sequence.getRepeat() == null ? "" : sequence.getRepeat().isForever() ? "  (repeat)" : "  (repeat " + sequence.getRepeat().getCount() + " times)";
		svg.append(text(10, 22, "sequence " + sequence.getName() + " for "
				+ (sequence.getRobotClass() == null || sequence.getRobotClass().eIsProxy() ? "?" : sequence.getRobotClass().getName()) + repeat,
				"font-size=\"15\" font-weight=\"bold\" fill=\"#1f2d3d\""));
		if (!variables.isEmpty()) {
			svg.append(text(10, 48, "Variables", "font-weight=\"bold\" fill=\"#33475b\""));
			for (int i = 0; i < variables.size(); i++) {
				double[] at = grid.positions().get(i);
				svg.append(text(24 + at[0], 48 + VARIABLE_LINE + at[1], Labels.variable(variables.get(i)),
						"font-family=\"DejaVu Sans Mono, monospace\" fill=\"#33475b\""));
			}
		}
		for (Lane lane : layout.lanes()) {
			Box band = lane.box();
			svg.append(String.format(Locale.ROOT, "  <g class=\"lane\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#f4f7fb\" stroke=\"#c9d3df\"/>"
					+ "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#dfe7f1\" stroke=\"#c9d3df\"/>%n", band.x(), band.y(), width,
					band.height(), band.x(), band.y(), LaneLayout.HEADER_WIDTH, band.height()));
			svg.append("  ").append(text(band.x() + 10, band.y() + 20, lane.name(), "font-weight=\"bold\" fill=\"#1f2d3d\"")).append("  </g>\n");
			if (lane.actions().isEmpty() && lane.resource() != null) {
				String offers = lane.resource().getActions().stream().map(Labels::signature).collect(Collectors.joining(", "));
				svg.append(text(LaneLayout.HEADER_WIDTH + 16, band.centerY() + 4, "offers " + offers, "font-style=\"italic\" fill=\"#7a8896\""));
			}
		}
		for (LaneLayout.Arrow arrow : layout.arrows()) {
			String points = arrow.points().stream().map(p -> String.format(Locale.ROOT, "%.1f,%.1f", p[0], p[1])).collect(Collectors.joining(" "));
			svg.append("  <polyline class=\"dependency\" points=\"").append(points)
					.append("\" fill=\"none\" stroke=\"#5d6b7a\" stroke-width=\"1.4\" marker-end=\"url(#arrow)\"/>\n");
		}
		for (var entry : layout.actions().entrySet()) {
			Action action = entry.getKey();
			Box box = entry.getValue();
			boolean conflict = inConflict.contains(action);
			svg.append(String.format(Locale.ROOT, "  <g class=\"action\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" rx=\"8\" fill=\"#ffffff\""
					+ " stroke=\"%s\" stroke-width=\"%s\"/>%n", box.x(), box.y(), box.width(), box.height(), conflict ? "#c62828" : "#4a78b0",
					conflict ? "2.5" : "1.5"));
			svg.append("    ").append(text(box.x() + ActionBox.PADDING, box.y() + ActionBox.NAME_BASELINE, action.getName(), "font-weight=\"bold\" fill=\"#1f2d3d\""));
			svg.append("    ").append(text(box.x() + box.width() - ActionBox.PADDING, box.y() + ActionBox.NAME_BASELINE, ActionBox.duration(action),
					"class=\"duration\" text-anchor=\"end\" font-size=\"11\" fill=\"#6b7c8f\""
							+ (ActionDurations.declared(action) == null ? " font-style=\"italic\"" : "")));
			svg.append("    ").append(text(box.x() + ActionBox.PADDING, box.y() + ActionBox.CALL_BASELINE, Labels.call(action), "fill=\"#33475b\"")).append("  </g>\n");
		}
		return svg.append("</svg>\n").toString();
	}

	private static String text(double x, double y, String content, String attributes) {
		return String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" %s>%s</text>%n", x, y, attributes, escape(content));
	}

	static String escape(String text) {
		return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
	}
}
