package org.robolanes.studio.launch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

/**
 * What a studio session may open: the sequence files under the path it was started with (a file
 * or a folder), named relative to it. Absolute names, '..' and symbolic links that lead outside are
 * refused, so no request can make the server read or write anything else.
 */
public final class StudioWorkspace {

	private final Path root;
	private final Path realRoot;
	private final Path singleFile;

	public StudioWorkspace(Path path) throws IOException {
		Path real = path.toRealPath();
		if (Files.isDirectory(real)) {
			root = path.toAbsolutePath().normalize();
			realRoot = real;
			singleFile = null;
		} else {
			root = path.toAbsolutePath().normalize().getParent();
			realRoot = real.getParent();
			singleFile = real.getFileName();
		}
	}

	/** The sequence files a user may open, relative to the root, '/'-separated and sorted. */
	public List<String> sequences() throws IOException {
		if (singleFile != null) {
			return List.of(singleFile.toString());
		}
		try (Stream<Path> files = Files.walk(realRoot)) {
			// Only what resolve() opens: a link to a file outside is not listed either.
			return files.filter(f -> f.toString().endsWith(".lanes") && Files.isRegularFile(f))
					.filter(f -> !realRoot.relativize(f).toString().contains("/node_modules/") && !realRoot.relativize(f).startsWith("target"))
					.map(f -> realRoot.relativize(f).toString().replace('\\', '/')).filter(name -> resolve(name).isPresent()).sorted().toList();
		}
	}

	/** The file a client names, if it is a sequence file inside the workspace; empty otherwise. */
	public java.util.Optional<Path> resolve(String name) {
		if (name == null || name.isBlank() || name.startsWith("/") || name.contains("\\") || name.contains("\0")) {
			return java.util.Optional.empty();
		}
		for (String segment : name.split("/")) {
			if (segment.equals("..")) {
				return java.util.Optional.empty();
			}
		}
		Path candidate = realRoot.resolve(name).normalize();
		try {
			Path real = candidate.toRealPath();
			boolean inside = real.startsWith(realRoot) && real.toString().endsWith(".lanes") && Files.isRegularFile(real);
			boolean allowed = singleFile == null || real.getFileName().equals(singleFile) && real.getParent().equals(realRoot);
			return inside && allowed ? java.util.Optional.of(real) : java.util.Optional.empty();
		} catch (IOException missing) {
			return java.util.Optional.empty();
		}
	}

	/** The folder shown to users. */
	public Path root() {
		return root;
	}

	/** The one file of a single-file session, or null for a folder. */
	public String singleFile() {
		return singleFile == null ? null : singleFile.toString();
	}
}
