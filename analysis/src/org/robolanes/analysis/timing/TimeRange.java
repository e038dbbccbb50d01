package org.robolanes.analysis.timing;

/** How long an action may take, in seconds; {@code defaulted} when neither it nor its definition says. */
public record TimeRange(double minimum, double maximum, boolean defaulted) {

	public boolean isFixed() {
		return minimum == maximum;
	}
}
