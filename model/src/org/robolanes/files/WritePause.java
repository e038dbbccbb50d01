package org.robolanes.files;

/**
 * A pause inside atomic writes, for tests that kill a real process while it writes: with
 * {@code -Drobolanes.test.writePauseMillis=N} the studio's saves and the generator's commits wait N
 * ms after each staged file and before each file takes effect. Without the property it does nothing.
 */
public final class WritePause {

	public static final String PROPERTY = "robolanes.test.writePauseMillis";

	private WritePause() {
	}

	public static void here() {
		long millis = Long.getLong(PROPERTY, 0);
		if (millis > 0) {
			try {
				Thread.sleep(millis);
			} catch (InterruptedException interrupted) {
				Thread.currentThread().interrupt();
			}
		}
	}
}
