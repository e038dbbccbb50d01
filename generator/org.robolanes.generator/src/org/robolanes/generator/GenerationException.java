package org.robolanes.generator;

import java.util.List;

/**
 * Generation refused or failed, with nothing written. Each problem reads
 * {@code template-path:line:column: message} when it has a place in a template, else a sentence.
 */
public final class GenerationException extends Exception {

	private static final long serialVersionUID = 1L;

	private final List<String> problems;

	public GenerationException(List<String> problems) {
		super(String.join("\n", problems));
		this.problems = List.copyOf(problems);
	}

	public GenerationException(String problem) {
		this(List.of(problem));
	}

	public List<String> problems() {
		return problems;
	}
}
