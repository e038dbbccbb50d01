package org.robolanes.render.layout;

import java.util.ArrayList;
import java.util.List;

/**
 * Where the variables go above the lanes: in columns of at most {@link #MAX_ROWS} lines, so that a
 * sequence with hundreds of variables still shows its lanes at the top of the picture. Lines are
 * monospaced, so a column is as wide as its longest line.
 */
public record VariableGrid(List<double[]> positions, double width, double height) {

	public static final int MAX_ROWS = 8;
	public static final double COLUMN_GAP = 28;

	/** The positions of {@code lines} (relative to the grid), {@code lineHeight} apart, in a font of {@code size} px. */
	public static VariableGrid of(List<String> lines, double size, double lineHeight) {
		List<double[]> positions = new ArrayList<>();
		double x = 0;
		double columnWidth = 0;
		for (int i = 0; i < lines.size(); i++) {
			int row = i % MAX_ROWS;
			if (row == 0 && i > 0) {
				x += columnWidth + COLUMN_GAP;
				columnWidth = 0;
			}
			positions.add(new double[] { x, row * lineHeight });
			columnWidth = Math.max(columnWidth, TextMetrics.monospacedWidth(lines.get(i), size));
		}
		return new VariableGrid(positions, x + columnWidth, Math.min(lines.size(), MAX_ROWS) * lineHeight);
	}
}
