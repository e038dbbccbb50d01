package org.robolanes.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Coverage-guided fuzzing (Jazzer) of what a user's file goes through: parse, link, validate and,
 * for a file without errors, simulate and generate. The seeds are the shipped examples (copied by
 * the build into this class's Inputs folder). Any answer is fine except a crash: an internal error
 * (exit code 3) or an exception escaping the tool. The build fuzzes for maxDuration; without
 * JAZZER_FUZZ=1 only the seeds and the saved findings are replayed. {@code bench/fuzz} fuzzes longer.
 */
class LanguagesFuzzTest {

	private static final Path FOLDER = folderWithTheExampleRobotClasses();

	@FuzzTest(maxDuration = "30s")
	void parseLinkValidate(byte[] input) throws IOException {
		String text = new String(input, StandardCharsets.UTF_8);
		// A mutated robot class stays a robot class; anything else is read as a sequence beside the examples' robot classes.
		Path file = text.contains("robot class") ? FOLDER.resolve("own/fuzzed.robotclass") : FOLDER.resolve("fuzzed.lanes");
		Files.writeString(file, text);
		if (run("validate", file.toString()) == Main.OK && file.toString().endsWith(".lanes")) {
			run("simulate", file.toString(), "--runs", "3");
			run("generate", file.toString(), "--target", "python", "-o", FOLDER.resolve("out").toString(), "--dry-run");
		}
	}

	/** The tool's exit code; an internal error is a finding. */
	private static int run(String... arguments) {
		CommandLine result = CommandLine.run(arguments);
		if (result.exitCode() == Main.INTERNAL) {
			throw new AssertionError("robolanes " + String.join(" ", arguments) + ": " + result.err());
		}
		return result.exitCode();
	}

	private static Path folderWithTheExampleRobotClasses() {
		try {
			Path folder = Files.createTempDirectory("robolanes-fuzz");
			Files.createDirectories(folder.resolve("own"));
			try (Stream<Path> examples = Files.walk(Path.of("examples"))) {
				for (Path robotClass : examples.filter(f -> f.toString().endsWith(".robotclass") && !f.startsWith("examples/broken")).toList()) {
					Files.copy(robotClass, folder.resolve(robotClass.getFileName()));
				}
			}
			return folder;
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
	}
}
