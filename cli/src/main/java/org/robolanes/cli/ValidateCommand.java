package org.robolanes.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** {@code robolanes validate FILE|DIR... [--format text|json]} */
final class ValidateCommand {

	private final PrintStream out;

	ValidateCommand(PrintStream out) {
		this.out = out;
	}

	int run(List<String> arguments) {
		List<String> paths = new ArrayList<>();
		String format = "text";
		for (int i = 0; i < arguments.size(); i++) {
			String argument = arguments.get(i);
			if (argument.equals("--format")) {
				if (i + 1 >= arguments.size()) {
					throw new UsageException("--format needs a value: text or json.");
				}
				format = arguments.get(++i);
			} else if (argument.startsWith("--format=")) {
				format = argument.substring("--format=".length());
			} else if (argument.startsWith("-") && argument.length() > 1) {
				throw new UsageException("Unknown option '" + argument + "' for validate. Options: --format text|json.");
			} else {
				paths.add(argument);
			}
		}
		if (!format.equals("text") && !format.equals("json")) {
			throw new UsageException("Unknown format '" + format + "'; use text or json.");
		}
		List<Path> files = ModelFiles.collect(paths);
		List<Diagnostic> diagnostics = ModelSet.load(files).validate();
		if (format.equals("json")) {
			out.println(DiagnosticsJson.toJson(diagnostics));
		} else {
			diagnostics.forEach(diagnostic -> out.println(diagnostic.toLine()));
			out.println(summary(diagnostics, files.size()));
		}
		return diagnostics.stream().anyMatch(Diagnostic::isError) ? Main.MODEL_ERRORS : Main.OK;
	}

	static String summary(List<Diagnostic> diagnostics, int fileCount) {
		long errors = diagnostics.stream().filter(d -> d.severity().equals("error")).count();
		long warnings = diagnostics.stream().filter(d -> d.severity().equals("warning")).count();
		long infos = diagnostics.size() - errors - warnings;
		String files = counted(fileCount, "file");
		if (diagnostics.isEmpty()) {
			return "No problems in " + files + ".";
		}
		return counted(errors, "error") + ", " + counted(warnings, "warning") + ", " + counted(infos, "info") + " in " + files + ".";
	}

	private static String counted(long count, String noun) {
		return count + " " + noun + (count == 1 ? "" : "s");
	}
}
