package org.robolanes.analysis.timing;

import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Duration;

/**
 * Where an action's duration comes from: its own {@code duration} in the sequence, else its
 * definition's in the robot class, else {@link #DEFAULT_SECONDS}, which the tools report as a default.
 */
public final class ActionDurations {

	/** The duration of an action nobody gave one: one second. */
	public static final double DEFAULT_SECONDS = 1.0;

	private ActionDurations() {
	}

	public static TimeRange of(Action action) {
		Duration duration = declared(action);
		if (duration == null) {
			return new TimeRange(DEFAULT_SECONDS, DEFAULT_SECONDS, true);
		}
		return new TimeRange(duration.minimumSeconds(), duration.maximumSeconds(), false);
	}

	/** The duration written for an action, in the sequence or else in the robot class; null when there is none. */
	public static Duration declared(Action action) {
		Duration duration = action.getDuration();
		ActionDefinition definition = action.getDefinition();
		if (duration == null && definition != null && !definition.eIsProxy()) {
			duration = definition.getDuration();
		}
		return duration == null || duration.getUnit() == null ? null : duration;
	}
}
