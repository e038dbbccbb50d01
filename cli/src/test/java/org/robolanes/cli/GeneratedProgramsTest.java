package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.analysis.RunLogChecker;
import org.robolanes.analysis.timing.ActionDurations;
import org.robolanes.analysis.timing.Schedule;
import org.robolanes.analysis.timing.TimingAnalysis;
import org.robolanes.generator.TemplateHelpers;

/**
 * Every shipped sequence, generated for every built-in target, accepted by the target's real
 * toolchain (nbc, mcs, python3) and, run on simulated adapters with several seeds, honouring the
 * run-time semantics as {@link RunLogChecker} judges them; and the C# and Python programs, run with
 * their nominal durations, doing things in the order {@code robolanes simulate} predicts.
 * ./run-tests installs the toolchains.
 */
class GeneratedProgramsTest {

	private static final int SEEDS = 8;
	/** How often a sequence that repeats for ever runs in a test. */
	private static final int FOREVER = 3;
	private static final Path NXC_HOST = Path.of("cli/src/test/resources/nxc-host").toAbsolutePath();
	/** Real seconds one iteration of a program under test takes: its model durations are scaled to it. */
	private static final double ITERATION_SECONDS = 0.15;
	/** Real seconds at least between two events the simulator puts at different times, in the agreement test. */
	private static final double EVENT_GAP_SECONDS = 0.06;

	@TempDir
	Path out;

	static Stream<Arguments> sequencesAndTargets() throws IOException {
		return everyPair(shippedSequences(), List.of("nxc", "csharp", "python"));
	}

	static Stream<Arguments> timedSequencesAndTargets() throws IOException {
		List<Path> sequences = new ArrayList<>(shippedSequences());
		sequences.add(Path.of("cli/src/test/resources/timing/press-shift.lanes"));
		return everyPair(sequences, List.of("csharp", "python"));
	}

	private static List<Path> shippedSequences() throws IOException {
		try (Stream<Path> files = Files.walk(Path.of("examples"))) {
			return files.filter(f -> f.toString().endsWith(".lanes") && !f.startsWith("examples/broken")).sorted().toList();
		}
	}

	private static Stream<Arguments> everyPair(List<Path> sequences, List<String> targets) {
		return sequences.stream().flatMap(sequence -> targets.stream().map(target -> Arguments.of(sequence, target)));
	}

	/** Generates the sequence for the target into the output folder, and returns the sequence. */
	private Sequence generate(Path file, String target) {
		CommandLine generated = CommandLine.run("generate", file.toString(), "--target", target, "-o", out.toString());
		assertEquals(Main.OK, generated.exitCode(), generated.out() + generated.err());
		return (Sequence) ModelSet.load(List.of(file)).resource(file).getContents().get(0);
	}

	@ParameterizedTest(name = "{0} for {1}")
	@MethodSource("sequencesAndTargets")
	void theGeneratedProgramCompilesAndHonoursTheLanes(Path file, String target) throws Exception {
		Sequence sequence = generate(file, target);
		String name = sequence.getName();
		int declared = new TemplateHelpers().iterations(sequence);
		int iterations = declared < 0 ? FOREVER : declared;
		double scale = ITERATION_SECONDS / TimingAnalysis.analyse(sequence, 1, 0, 1).nominal().makespan();
		String timeScale = String.valueOf(scale);
		List<List<String>> logs = new ArrayList<>();
		switch (target) {
			case "nxc" -> {
				run("nbc", "-sm-", "-O=" + name + ".rxe", name + ".nxc");
				run("nbc", "-sm-", "-D=RL_SIM", "-O=" + name + "-simulated.rxe", name + ".nxc");
				long permille = Math.max(1, Math.round(scale * 1000));
				run("gcc", "-O1", "-Wall", "-Werror", "-Wno-unused-function", "-Wno-unused-variable", "-pthread", "-I.", "-I" + NXC_HOST,
						"-DRL_PROGRAM=\"" + name + ".nxc\"", "-DRL_TIME_PERMILLE=" + permille, NXC_HOST.resolve("host_main.c").toString(), "-o",
						"host-" + name);
				for (int seed = 1; seed <= SEEDS; seed++) {
					logs.add(run("./host-" + name, "--seed", "" + seed, "--iterations", "" + iterations));
					assertEveryActionTookItsDuration(sequence, logs.get(logs.size() - 1), permille);
				}
			}
			case "csharp" -> {
				run("bash", "build-" + name + ".sh");
				for (int seed = 1; seed <= SEEDS; seed++) {
					logs.add(run("mono", name + ".exe", "--seed", "" + seed, "--iterations", "" + iterations, "--time-scale", timeScale));
				}
			}
			case "python" -> {
				run("python3", "-m", "compileall", "-q", ".");
				for (int seed = 1; seed <= SEEDS; seed++) {
					logs.add(run("python3", new TemplateHelpers().snake(name) + ".py", "--seed", "" + seed, "--iterations", "" + iterations, "--time-scale",
							timeScale));
				}
			}
			default -> fail("no check for target " + target);
		}
		for (List<String> log : logs) {
			assertEquals(List.of(), RunLogChecker.check(sequence, log, iterations), () -> "run log:\n" + String.join("\n", log));
			assertTrue(log.stream().anyMatch(line -> line.contains(" START ")), "the program ran");
		}
	}

	/** Each action of a simulated NXC run took at least its shortest declared duration, scaled ({@code Wait} takes whole ms). */
	private static void assertEveryActionTookItsDuration(Sequence sequence, List<String> log, long permille) {
		Map<String, Double> started = new HashMap<>();
		for (String line : log) {
			String[] fields = line.split(" ");
			if (fields.length != 5 || !fields[1].equals("START") && !fields[1].equals("FINISH")) {
				continue;
			}
			String run = fields[2] + " " + fields[4];
			double time = Double.parseDouble(fields[0]);
			if (fields[1].equals("START")) {
				started.put(run, time);
			} else {
				Action action = sequence.getActions().stream().filter(a -> a.getName().equals(fields[2])).findFirst().orElseThrow();
				double shortest = ActionDurations.of(action).minimum() * permille;
				double took = time - started.get(run);
				assertTrue(took >= shortest - 1.5, () -> run + " took " + took + " ms, less than its " + shortest + " ms:\n" + String.join("\n", log));
			}
		}
	}

	/**
	 * With --nominal every simulated action sleeps the middle of its declared duration, as the
	 * simulator assumes, so the program's START and FINISH events must come in the order of the
	 * simulated times (events the simulator puts at the same time may come in either order). The
	 * durations are scaled so that distinct simulated times lie {@link #EVENT_GAP_SECONDS} apart.
	 */
	@ParameterizedTest(name = "{0} for {1}")
	@MethodSource("timedSequencesAndTargets")
	void theNominalRunFollowsTheSimulatedSchedule(Path file, String target) throws Exception {
		Sequence sequence = generate(file, target);
		int declared = new TemplateHelpers().iterations(sequence);
		int iterations = declared < 0 ? 2 : declared;
		Schedule schedule = TimingAnalysis.analyse(sequence, 1, 0, 1).nominal();
		Map<String, Double> simulated = new HashMap<>();
		TreeSet<Double> times = new TreeSet<>();
		for (int k = 0; k < iterations; k++) {
			for (int a = 0; a < schedule.size(); a++) {
				String key = schedule.action(a).getName() + " " + k;
				simulated.put("START " + key, k * schedule.makespan() + schedule.start(a));
				simulated.put("FINISH " + key, k * schedule.makespan() + schedule.finish(a));
			}
		}
		times.addAll(simulated.values());
		double gap = Double.MAX_VALUE;
		for (Double time = times.first(); times.higher(time) != null; time = times.higher(time)) {
			gap = Math.min(gap, times.higher(time) - time);
		}
		double scale = EVENT_GAP_SECONDS / gap;
		assertTrue(scale * iterations * schedule.makespan() < 10, "the scaled run of " + file + " would take too long");
		String[] options = { "--nominal", "--seed", "1", "--iterations", "" + iterations, "--time-scale", String.valueOf(scale) };
		List<String> log = switch (target) {
			case "csharp" -> {
				run("bash", "build-" + sequence.getName() + ".sh");
				yield run(concat(new String[] { "mono", sequence.getName() + ".exe" }, options));
			}
			case "python" -> run(concat(new String[] { "python3", new TemplateHelpers().snake(sequence.getName()) + ".py" }, options));
			default -> throw new AssertionError(target);
		};
		assertEquals(List.of(), RunLogChecker.check(sequence, log, iterations), () -> "run log:\n" + String.join("\n", log));
		String previous = null;
		double previousTime = 0;
		for (String line : log) {
			String[] fields = line.split(" ");
			if (fields.length == 5 && (fields[1].equals("START") || fields[1].equals("FINISH"))) {
				String event = fields[1] + " " + fields[2] + " " + fields[4];
				double time = simulated.get(event);
				String before = previous;
				double beforeTime = previousTime;
				assertTrue(time >= previousTime - 1e-9, () -> "the simulator has '" + event + "' at " + time + " s, before '" + before + "' at " + beforeTime
						+ " s, but the program did it later:\n" + String.join("\n", log));
				previous = event;
				previousTime = time;
				if (fields[1].equals("FINISH")) {
					double realMs = Double.parseDouble(fields[0]);
					assertTrue(realMs >= 0.95 * time * scale * 1000 - 2, () -> event + " at " + realMs + " ms came sooner than its scaled duration allows");
				}
			}
		}
	}

	private static String[] concat(String[] command, String[] options) {
		return Stream.concat(Stream.of(command), Stream.of(options)).toArray(String[]::new);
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
