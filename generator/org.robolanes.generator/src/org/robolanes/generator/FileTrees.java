package org.robolanes.generator;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;

/** Folders of files made for a while: staging folders, unpacked targets, scratch space. */
public final class FileTrees {

	private FileTrees() {
	}

	/**
	 * Deletes a folder and everything in it, as far as it can: what is left of such a folder is
	 * harmless (a later run ignores it, or the system's temporary-file cleanup removes it).
	 */
	public static void deleteQuietly(Path root) {
		try (Stream<Path> paths = Files.walk(root)) {
			for (Path path : paths.sorted(Comparator.reverseOrder()).toList()) {
				Files.deleteIfExists(path);
			}
		} catch (IOException leftOver) {
			// See above: nothing depends on it being gone.
		}
	}
}
