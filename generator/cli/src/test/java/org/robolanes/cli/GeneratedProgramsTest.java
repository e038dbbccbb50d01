package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.robolanes.Sequence;
import org.robolanes.analysis.RunLogChecker;
import org.robolanes.generator.TemplateHelpers;

/**
 * Every shipped sequence, generated for every built-in target, accepted by the target's real
 * toolchain (nbc, mcs, python3) and, run on simulated adapters with several seeds, honouring the
 * run-time semantics as {@link RunLogChecker} judges them. ./run-tests installs the toolchains.
 */
class GeneratedProgramsTest {

	private static final int SEEDS = 8;
	/** How often a sequence that repeats for ever runs in a test. */
	private static final int FOREVER = 3;
	private static final Path NXC_HOST = Path.of("generator/cli/src/test/resources/nxc-host").toAbsolutePath();

	@TempDir
	Path out;

	static Stream<Arguments> sequencesAndTargets() throws IOException {
		List<Arguments> cases = new ArrayList<>();
		try (Stream<Path> files = Files.walk(Path.of("examples"))) {
			for (Path sequence : files.filter(f -> f.toString().endsWith(".lanes") && !f.startsWith("examples/broken")).sorted().toList()) {
				for (String target : List.of("nxc", "csharp", "python")) {
					cases.add(Arguments.of(sequence, target));
				}
			}
		}
		return cases.stream();
	}

	@ParameterizedTest(name = "{0} for {1}")
	@MethodSource("sequencesAndTargets")
	void theGeneratedProgramCompilesAndHonoursTheLanes(Path file, String target) throws Exception {
		CommandLine generated = CommandLine.run("generate", file.toString(), "--target", target, "-o", out.toString());
		assertEquals(Main.OK, generated.exitCode(), generated.out() + generated.err());
		Sequence sequence = (Sequence) ModelSet.load(List.of(file)).resource(file).getContents().get(0);
		String name = sequence.getName();
		int declared = new TemplateHelpers().iterations(sequence);
		int iterations = declared < 0 ? FOREVER : declared;
		List<List<String>> logs = new ArrayList<>();
		switch (target) {
			case "nxc" -> {
				run("nbc", "-sm-", "-O=" + name + ".rxe", name + ".nxc");
				run("nbc", "-sm-", "-D=RL_SIM", "-O=" + name + "-simulated.rxe", name + ".nxc");
				run("gcc", "-O1", "-Wall", "-Werror", "-Wno-unused-function", "-Wno-unused-variable", "-pthread", "-I.", "-I" + NXC_HOST,
						"-DRL_PROGRAM=\"" + name + ".nxc\"", NXC_HOST.resolve("host_main.c").toString(), "-o", "host-" + name);
				for (int seed = 1; seed <= SEEDS; seed++) {
					logs.add(run("./host-" + name, "--seed", "" + seed, "--iterations", "" + iterations));
				}
			}
			case "csharp" -> {
				run("bash", "build-" + name + ".sh");
				for (int seed = 1; seed <= SEEDS; seed++) {
					logs.add(run("mono", name + ".exe", "--seed", "" + seed, "--iterations", "" + iterations));
				}
			}
			case "python" -> {
				run("python3", "-m", "compileall", "-q", ".");
				for (int seed = 1; seed <= SEEDS; seed++) {
					logs.add(run("python3", new TemplateHelpers().snake(name) + ".py", "--seed", "" + seed, "--iterations", "" + iterations));
				}
			}
			default -> fail("no check for target " + target);
		}
		for (List<String> log : logs) {
			assertEquals(List.of(), RunLogChecker.check(sequence, log, iterations), () -> "run log:\n" + String.join("\n", log));
			assertTrue(log.stream().anyMatch(line -> line.contains(" START ")), "the program ran");
		}
	}

	/** Runs a toolchain command in the output folder; fails with its output unless it succeeds. */
	private List<String> run(String... command) throws IOException, InterruptedException {
		Process process;
		try {
			process = new ProcessBuilder(command).directory(out.toFile()).redirectErrorStream(true).start();
		} catch (IOException missing) {
			throw new AssertionError(command[0] + " is not installed; ./run-tests installs the toolchains (nbc, mono-mcs, mono-runtime, gcc)",
					missing);
		}
		byte[] output = process.getInputStream().readAllBytes();
		if (!process.waitFor(120, TimeUnit.SECONDS)) {
			process.destroyForcibly();
			fail(String.join(" ", command) + " did not finish within two minutes");
		}
		String text = new String(output, StandardCharsets.UTF_8);
		assertEquals(0, process.exitValue(), () -> String.join(" ", command) + " failed:\n" + text);
		assertTrue(!text.contains("# Error"), () -> String.join(" ", command) + " reported errors:\n" + text);
		return text.lines().toList();
	}
}
