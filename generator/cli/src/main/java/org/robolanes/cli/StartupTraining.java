package org.robolanes.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

import org.robolanes.generator.Target;
import org.robolanes.generator.Targets;

/**
 * {@code java -XX:AOTCacheOutput=FILE -cp robolanes.jar org.robolanes.cli.StartupTraining EXAMPLES}: the
 * fixed workload from which releng/aot.sh makes the JVM's start-up cache (a JDK 25 AOT cache), once
 * per build. It runs the commands in-process on the shipped examples, so that the classes they load
 * and the profiles of their hot methods end up in the cache: validate every example (text and JSON),
 * list the targets, generate each valid sequence for every built-in target (a few times over), render
 * and simulate one. Everything is written to a temporary folder and deleted. A step with an
 * unexpected result (an example edited into an error, say) is listed on standard error but does not
 * stop the training: the cache is still worth having. StartupTrainingTest checks that no step fails
 * on the shipped examples.
 */
public final class StartupTraining {

	/**
	 * How often each generation runs. The cache keeps the profiles of methods that ran often enough:
	 * after four rounds a 10k-action nxc generation took about 3.1 s instead of 3.4 s with one
	 * (and 3.8-4.4 s without a cache); the training takes about 1.5 s longer.
	 */
	private static final int GENERATION_ROUNDS = 4;

	public static void main(String[] args) throws IOException {
		if (args.length != 1) {
			System.err.println("Usage: StartupTraining EXAMPLES-FOLDER");
			System.exit(Main.USAGE);
		}
		Path scratch = Files.createTempDirectory("robolanes-training");
		try {
			run(Path.of(args[0]), scratch).forEach(step -> System.err.println("training: " + step));
		} finally {
			deleteTree(scratch);
		}
		// A thread a command left behind must not keep the launcher waiting.
		System.exit(Main.OK);
	}

	/** Runs the workload, writing only under scratch; returns the steps that did not give their usual result. */
	static List<String> run(Path examples, Path scratch) throws IOException {
		List<String> failed = new ArrayList<>();
		// examples/broken/ holds an error of each kind, so the whole folder has errors and exercises every rule.
		expect(Main.MODEL_ERRORS, failed, "validate", examples.toString());
		expect(Main.MODEL_ERRORS, failed, "validate", examples.toString(), "--format", "json");
		expect(Main.OK, failed, "targets");
		List<Path> sequences;
		try (Stream<Path> files = Files.walk(examples)) {
			sequences = files.filter(f -> f.toString().endsWith(".lanes") && !f.startsWith(examples.resolve("broken"))).sorted().toList();
		}
		if (sequences.isEmpty()) {
			failed.add("no sequences outside broken/ in " + examples);
			return failed;
		}
		for (int round = 1; round <= GENERATION_ROUNDS; round++) {
			for (Path sequence : sequences) {
				for (Target target : Targets.builtIn()) {
					Path out = scratch.resolve(round + "-" + sequence.getFileName() + "-" + target.name());
					expect(Main.OK, failed, "generate", sequence.toString(), "--target", target.name(), "-o", out.toString());
				}
			}
		}
		String first = sequences.get(0).toString();
		expect(Main.OK, failed, "render", first, "-o", scratch.resolve("lanes.svg").toString());
		expect(Main.OK, failed, "simulate", first, "--runs", "200", "--gantt", scratch.resolve("gantt.html").toString());
		return failed;
	}

	private static void expect(int exitCode, List<String> failed, String... args) {
		PrintStream nowhere = new PrintStream(OutputStream.nullOutputStream(), false, StandardCharsets.UTF_8);
		int actual = new Main(InputStream.nullInputStream(), nowhere, nowhere).run(args);
		if (actual != exitCode) {
			failed.add("robolanes " + String.join(" ", args) + " exited with " + actual + ", not " + exitCode);
		}
	}

	private static void deleteTree(Path folder) throws IOException {
		try (Stream<Path> files = Files.walk(folder)) {
			for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
				Files.delete(file);
			}
		}
	}
}
