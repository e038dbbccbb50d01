package org.robolanes.cli;

/** A problem with how the tool was called or with the files it was given; exit code 2. */
final class UsageException extends RuntimeException {

	private static final long serialVersionUID = 1L;

	UsageException(String message) {
		super(message);
	}
}
