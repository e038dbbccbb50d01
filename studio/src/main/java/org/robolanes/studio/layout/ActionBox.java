package org.robolanes.studio.layout;

import org.robolanes.Action;
import org.robolanes.analysis.Labels;
import org.robolanes.studio.layout.LaneLayout.Size;

/**
 * An action's box, as the editor and {@code robolanes render} draw it: its name in bold over its
 * call, in 12 px DejaVu Sans, with the baselines and padding below.
 */
public final class ActionBox {

	public static final double FONT_SIZE = 12;
	public static final double PADDING = 12;
	public static final double HEIGHT = 42;
	public static final double MIN_WIDTH = 90;
	/** Baselines of the name and the call, from the top of the box. */
	public static final double NAME_BASELINE = 17;
	public static final double CALL_BASELINE = 33;

	private ActionBox() {
	}

	public static Size size(Action action) {
		double text = Math.max(TextMetrics.width(String.valueOf(action.getName()), FONT_SIZE, true),
				TextMetrics.width(Labels.call(action), FONT_SIZE, false));
		return new Size(Math.max(MIN_WIDTH, Math.ceil(text) + 2 * PADDING), HEIGHT);
	}
}
