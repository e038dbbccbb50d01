package org.robolanes.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.robolanes.Sequence;
import org.robolanes.generator.CodeGenerator;
import org.robolanes.generator.Targets;

/**
 * {@code bench/generate SIZE TARGET}: generates code for the layered sequence of SIZE actions that
 * bench/validate uses, with one built-in target, and prints the generation time (templates plus the
 * atomic commit to disk), what was written, and the process's peak resident memory.
 */
public final class GenerateBenchmark {

	public static void main(String[] args) throws Exception {
		int size = Integer.parseInt(args[0]);
		String target = args[1];
		Sequence sequence = LayeredSequences.load(size);
		Path out = Path.of(sequence.eResource().getURI().toFileString()).resolveSibling("out");
		long start = System.nanoTime();
		CodeGenerator.Result result = new CodeGenerator().generate(sequence, Targets.find(target, java.util.List.of()), out, false);
		long generated = System.nanoTime();
		System.out.printf("%8d actions  %-7s generate %7.0f ms  %6d files %8.0f KB  peak RSS %5d MB%n", size, target,
				(generated - start) / 1e6, result.files().size(), bytesUnder(out) / 1024.0, ValidateBenchmark.peakResidentMegabytes());
	}

	private static long bytesUnder(Path folder) throws IOException {
		try (Stream<Path> files = Files.walk(folder)) {
			return files.filter(Files::isRegularFile).mapToLong(f -> f.toFile().length()).sum();
		}
	}
}
