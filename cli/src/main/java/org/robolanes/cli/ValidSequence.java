package org.robolanes.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;

import org.robolanes.Sequence;

/**
 * Loads the one sequence a command works on and validates it: with errors, prints them as
 * {@code robolanes validate} does and says that the command will not go on.
 */
final class ValidSequence {

	private ValidSequence() {
	}

	/** The sequence, or null after the errors were printed. */
	static Sequence load(Path file, String refusal, PrintStream out, PrintStream err) {
		ModelSet models = ModelSet.load(List.of(file));
		List<Diagnostic> diagnostics = models.validate();
		if (diagnostics.stream().anyMatch(Diagnostic::isError)) {
			diagnostics.forEach(d -> out.println(d.toLine()));
			out.println(ValidateCommand.summary(diagnostics, 1));
			err.println("robolanes: " + refusal + ": " + file + " has errors; fix them first.");
			return null;
		}
		return (Sequence) models.resource(file).getContents().get(0);
	}

	/** The one .lanes file named, or a usage error: {@code task} says what for, {@code onlySequences} why not another file. */
	static Path file(List<String> positional, String task, String onlySequences) {
		if (positional.size() != 1) {
			throw new UsageException("Name exactly one .lanes file to " + task + ".");
		}
		Path file = ModelFiles.collect(positional).get(0);
		if (!"lanes".equals(ModelFiles.extensionOf(file))) {
			throw new UsageException(file + ": " + onlySequences + ".");
		}
		return file;
	}
}
