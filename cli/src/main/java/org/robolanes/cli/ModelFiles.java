package org.robolanes.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;

/** The RoboLanes files named on the command line: files as given, folders searched for them. */
final class ModelFiles {

	static final Set<String> EXTENSIONS = Set.of("robotclass", "lanes");

	/** Folders never searched: build output, dependencies, version control. */
	private static final Set<String> SKIPPED_FOLDERS = Set.of("target", "node_modules", "bin");

	private ModelFiles() {
	}

	/** Every RoboLanes file the arguments name, each once, in argument order and sorted within folders. */
	static List<Path> collect(List<String> arguments) {
		if (arguments.isEmpty()) {
			throw new UsageException("Name at least one .robotclass or .lanes file, or a folder holding them.");
		}
		List<Path> files = new ArrayList<>();
		for (String argument : arguments) {
			Path path = Path.of(argument);
			if (!Files.exists(path)) {
				throw new UsageException(argument + ": no such file or folder.");
			}
			List<Path> found = Files.isDirectory(path) ? search(path) : List.of(checkedFile(path));
			if (found.isEmpty()) {
				throw new UsageException(argument + ": this folder holds no RoboLanes files (.robotclass, .lanes).");
			}
			found.stream().filter(file -> !files.contains(file)).forEach(files::add);
		}
		return files;
	}

	private static Path checkedFile(Path file) {
		if (!EXTENSIONS.contains(extensionOf(file))) {
			throw new UsageException(file + ": not a RoboLanes file; expected a .robotclass or .lanes file.");
		}
		if (!Files.isReadable(file)) {
			throw new UsageException(file + ": cannot be read (check its permissions).");
		}
		return file.normalize();
	}

	private static List<Path> search(Path folder) {
		try (Stream<Path> walk = Files.walk(folder)) {
			TreeSet<Path> found = new TreeSet<>();
			walk.filter(Files::isRegularFile).filter(file -> EXTENSIONS.contains(extensionOf(file)))
					.filter(file -> !inSkippedFolder(folder, file)).forEach(file -> found.add(checkedFile(file)));
			return List.copyOf(found);
		} catch (IOException | UncheckedIOException unreadable) {
			throw new UsageException(folder + ": cannot be searched (" + unreadable.getMessage() + ").");
		}
	}

	private static boolean inSkippedFolder(Path root, Path file) {
		for (Path segment : root.relativize(file.getParent() == null ? file : file.getParent())) {
			String name = segment.toString();
			if (SKIPPED_FOLDERS.contains(name) || name.startsWith(".") && name.length() > 1 && !name.equals("..")) {
				return true;
			}
		}
		return false;
	}

	static String extensionOf(Path file) {
		String name = file.getFileName().toString();
		int dot = name.lastIndexOf('.');
		return dot < 0 ? "" : name.substring(dot + 1);
	}
}
