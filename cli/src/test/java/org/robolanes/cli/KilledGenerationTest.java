package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.BooleanSupplier;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robolanes.files.WritePause;

/**
 * {@code robolanes generate} in a real process, killed with SIGKILL while it writes (the write pause
 * of {@link WritePause} holds it there): no file is ever half-written, and the next run cleans up.
 */
class KilledGenerationTest {

	@TempDir
	Path folder;

	private Path sequence;
	private Path out;
	private Map<Path, String> before;
	private Map<Path, String> after;

	/** The output of a first generation, and what the edited sequence generates (in a folder of its own). */
	@BeforeEach
	void generateOnceThenEditTheSequence() throws IOException {
		Files.copy(Path.of("examples/service-robot/service-robot.robotclass"), folder.resolve("service-robot.robotclass"));
		sequence = Files.copy(Path.of("examples/service-robot/grasp.lanes"), folder.resolve("grasp.lanes"));
		out = folder.resolve("out");
		assertEquals(Main.OK, CommandLine.run("generate", sequence.toString(), "--target", "csharp", "-o", out.toString()).exitCode());
		before = contents(out);
		Files.writeString(sequence, Files.readString(sequence).replace("x: 1.2", "x: 1.5").replace("grasp:    LeftArm.CloseGripper() after reach",
				"grasp:    LeftArm.CloseGripper() after reach\n    release:  LeftArm.OpenGripper() after grasp"));
		Path expected = folder.resolve("expected");
		assertEquals(Main.OK, CommandLine.run("generate", sequence.toString(), "--target", "csharp", "-o", expected.toString()).exitCode());
		after = contents(expected);
		assertTrue(before.keySet().stream().anyMatch(file -> !before.get(file).equals(after.get(file))), "the edit changes generated files");
	}

	@Test
	void killedWhileStagingTheOldFilesAreAllIntact() throws Exception {
		Process generate = startGenerate(Duration.ofSeconds(5));
		awaitOrKill(generate, () -> stagingFolders().findAny().isPresent());
		generate.destroyForcibly().waitFor();

		assertEquals(before, contents(out), "every file is as the last finished run left it");
		assertEquals(Main.OK, CommandLine.run("generate", sequence.toString(), "--target", "csharp", "-o", out.toString()).exitCode());
		assertEquals(after, contents(out));
		assertFalse(stagingFolders().findAny().isPresent(), "the next run removed the killed run's staging folder");
	}

	@Test
	void killedWhileMovingFilesIntoPlaceEachFileIsWholeOldOrWholeNew() throws Exception {
		Process generate = startGenerate(Duration.ofSeconds(1));
		awaitOrKill(generate, () -> contents(out).entrySet().stream().anyMatch(file -> !file.getValue().equals(before.get(file.getKey()))));
		generate.destroyForcibly().waitFor();

		Map<Path, String> now = contents(out);
		assertTrue(now.keySet().containsAll(before.keySet()), "no file went missing");
		for (Path file : now.keySet()) {
			assertTrue(now.get(file).equals(before.get(file)) || now.get(file).equals(after.get(file)), file + " is neither the old nor the new file");
		}
		long changing = after.keySet().stream().filter(file -> !after.get(file).equals(before.get(file))).count();
		long replaced = now.keySet().stream().filter(file -> !now.get(file).equals(before.get(file))).count();
		assertTrue(replaced >= 1 && replaced < changing, "killed in the middle: " + replaced + " of " + changing + " changed files in place");
	}

	/** The tool as a separate JVM, pausing at each write. */
	private Process startGenerate(Duration pause) throws IOException {
		Path java = Path.of(System.getProperty("java.home"), "bin", "java");
		return new ProcessBuilder(java.toString(), "-D" + WritePause.PROPERTY + "=" + pause.toMillis(), "-cp", System.getProperty("java.class.path"),
				Main.class.getName(), "generate", sequence.toString(), "--target", "csharp", "-o", out.toString())
				.redirectErrorStream(true).redirectOutput(folder.resolve("generate.log").toFile()).start();
	}

	private void awaitOrKill(Process process, BooleanSupplier condition) throws Exception {
		long deadline = System.nanoTime() + Duration.ofSeconds(60).toNanos();
		while (!condition.getAsBoolean()) {
			if (!process.isAlive() || System.nanoTime() > deadline) {
				process.destroyForcibly();
				throw new AssertionError("the write never started: " + Files.readString(folder.resolve("generate.log")));
			}
			Thread.sleep(20);
		}
	}

	private Stream<Path> stagingFolders() {
		try (Stream<Path> entries = Files.list(out)) {
			return entries.filter(entry -> entry.getFileName().toString().startsWith(".robolanes-staging-")).toList().stream();
		} catch (IOException e) {
			throw new AssertionError(e);
		}
	}

	/** Every generated file under the folder (staging folders aside), by relative path. */
	private static Map<Path, String> contents(Path root) {
		Map<Path, String> files = new TreeMap<>();
		try (Stream<Path> walk = Files.walk(root)) {
			for (Path file : walk.filter(Files::isRegularFile).toList()) {
				Path relative = root.relativize(file);
				if (!relative.getName(0).toString().startsWith(".robolanes-staging-")) {
					files.put(relative, Files.readString(file));
				}
			}
		} catch (IOException e) {
			throw new AssertionError(e);
		}
		return files;
	}
}
