package org.robolanes.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;

import org.robolanes.generator.GenerationException;
import org.robolanes.generator.Target;
import org.robolanes.generator.Targets;

/** {@code robolanes targets [--target-path DIR]...}: the built-in targets and those found in the target path. */
final class TargetsCommand {

	private final PrintStream out;

	TargetsCommand(PrintStream out) {
		this.out = out;
	}

	int run(List<String> arguments) {
		Arguments options = Arguments.parse(arguments, List.of("--target-path"), List.of());
		if (!options.positional().isEmpty()) {
			throw new UsageException("targets takes no file names; it lists the targets (use --target-path DIR to add folders).");
		}
		List<Target> targets = new ArrayList<>();
		try {
			targets.addAll(Targets.under(GenerateCommand.TargetPath.of(options.values("--target-path"))));
		} catch (GenerationException e) {
			throw new UsageException(e.getMessage());
		}
		targets.addAll(Targets.builtIn());
		for (Target target : targets) {
			out.println(target.name() + "  (" + target.origin() + ")");
			out.println("    " + target.description());
			out.println("    files: " + String.join(", ", target.extensions().stream().map(e -> "." + e).toList())
					+ (target.check().isEmpty() ? "" : "; checked with: " + target.check()));
		}
		return Main.OK;
	}
}
