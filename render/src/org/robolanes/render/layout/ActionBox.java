package org.robolanes.render.layout;

import org.robolanes.Action;
import org.robolanes.Duration;
import org.robolanes.analysis.timing.ActionDurations;
import org.robolanes.edit.Labels;
import org.robolanes.render.layout.LaneLayout.Size;

/**
 * An action's box, as the editor and {@code robolanes render} draw it: its name in bold over its
 * call, in 12 px DejaVu Sans, with the baselines and padding below; its duration in 11 px at the
 * right end of the name's line.
 */
public final class ActionBox {

	public static final double FONT_SIZE = 12;
	public static final double PADDING = 12;
	public static final double HEIGHT = 42;
	public static final double MIN_WIDTH = 90;
	/** Baselines of the name and the call, from the top of the box. */
	public static final double NAME_BASELINE = 17;
	public static final double CALL_BASELINE = 33;
	public static final double DURATION_FONT_SIZE = 11;
	/** Space between the name and the duration. */
	private static final double DURATION_GAP = 10;

	private ActionBox() {
	}

	public static Size size(Action action) {
		double nameLine = TextMetrics.width(String.valueOf(action.getName()), FONT_SIZE, true) + DURATION_GAP
				+ TextMetrics.width(duration(action), DURATION_FONT_SIZE, false);
		double text = Math.max(nameLine, TextMetrics.width(Labels.call(action), FONT_SIZE, false));
		return new Size(Math.max(MIN_WIDTH, Math.ceil(text) + 2 * PADDING), HEIGHT);
	}

	/** {@code 2 .. 6 s} as declared (in the sequence or the robot class), or the default, {@code 1 s?}. */
	public static String duration(Action action) {
		Duration declared = ActionDurations.declared(action);
		return declared != null ? Labels.duration(declared) : Labels.decimal(ActionDurations.DEFAULT_SECONDS) + " s?";
	}
}
