package org.robolanes.ui.commands;

/** Why a command cannot run, in words for the user (shown in a dialog, never as a stack trace). */
final class CommandProblem extends Exception {

	private static final long serialVersionUID = 1L;

	CommandProblem(String message) {
		super(message);
	}
}
