package org.robolanes.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** {@code WriteBenchSequence FOLDER SIZE}: writes the benchmark robot class and one layered sequence of SIZE actions. */
public final class WriteBenchSequence {

	private WriteBenchSequence() {
	}

	public static void main(String[] args) throws IOException {
		Path folder = Path.of(args[0]);
		int size = Integer.parseInt(args[1]);
		Files.createDirectories(folder);
		Files.writeString(folder.resolve("bench.robotclass"), LayeredSequences.robotClass());
		Files.writeString(folder.resolve("bench-" + size + ".lanes"), LayeredSequences.sequence(size, 42));
	}
}
