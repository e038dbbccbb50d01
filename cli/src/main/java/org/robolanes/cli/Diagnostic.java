package org.robolanes.cli;

import java.util.Comparator;
import java.util.Locale;

import org.eclipse.xtext.validation.Issue;

/** One diagnostic as the command line reports it; lines and columns count from 1. */
record Diagnostic(String file, int line, int column, int endLine, int endColumn, String severity, String message, String code) {

	static final Comparator<Diagnostic> BY_POSITION = Comparator.comparing(Diagnostic::file)
			.thenComparingInt(Diagnostic::line).thenComparingInt(Diagnostic::column).thenComparing(Diagnostic::code,
					Comparator.nullsFirst(Comparator.naturalOrder())).thenComparing(Diagnostic::message);

	static Diagnostic of(String file, Issue issue) {
		int line = orOne(issue.getLineNumber());
		int column = orOne(issue.getColumn());
		return new Diagnostic(file, line, column, Math.max(line, orOne(issue.getLineNumberEnd())),
				issue.getColumnEnd() == null ? column : issue.getColumnEnd(), issue.getSeverity().name().toLowerCase(Locale.ROOT),
				issue.getMessage(), issue.getCode());
	}

	boolean isError() {
		return "error".equals(severity);
	}

	/** {@code path:line:column: severity: message [code]} */
	String toLine() {
		return file + ":" + line + ":" + column + ": " + severity + ": " + message + (code == null ? "" : " [" + code + "]");
	}

	private static int orOne(Integer value) {
		return value == null || value < 1 ? 1 : value;
	}
}
