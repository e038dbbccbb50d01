package org.robolanes.studio.files;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.util.UUID;

/**
 * Writes a file so that it is never seen half-written: the text goes to a temporary file beside it,
 * which then replaces the file in one atomic rename. A crash leaves either the old file or the new
 * one. The file keeps its permissions; a new one gets the usual ones (the process's umask), not the
 * owner-only mode of {@link Files#createTempFile}.
 */
public final class AtomicFile {

	private AtomicFile() {
	}

	public static void write(Path file, String text) throws IOException {
		Path folder = file.toAbsolutePath().getParent();
		Path temporary = folder.resolve("." + file.getFileName() + "." + UUID.randomUUID() + ".tmp");
		try {
			Files.writeString(temporary, text, StandardCharsets.UTF_8, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE);
			PosixFileAttributeView permissions = Files.getFileAttributeView(temporary, PosixFileAttributeView.class);
			if (permissions != null && Files.exists(file)) {
				permissions.setPermissions(Files.getPosixFilePermissions(file));
			}
			try {
				Files.move(temporary, file, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
			} catch (AtomicMoveNotSupportedException unsupported) {
				Files.move(temporary, file, StandardCopyOption.REPLACE_EXISTING);
			}
		} finally {
			Files.deleteIfExists(temporary);
		}
	}
}
