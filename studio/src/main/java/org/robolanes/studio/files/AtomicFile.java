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

import org.robolanes.files.WritePause;

/**
 * Writes a file so that it is never seen half-written: the text goes to a temporary file beside it,
 * which then replaces the file in one atomic rename. A crash leaves either the old file or the new
 * one. The file keeps its permissions; a new one gets the usual ones (the process's umask), not the
 * owner-only mode of {@link Files#createTempFile}.
 */
public final class AtomicFile {

	private AtomicFile() {
	}

	/** What runs at the last moment before the new text replaces the file. */
	@FunctionalInterface
	public interface LastLook {
		void beforeReplacing() throws IOException;
	}

	public static void write(Path file, String text) throws IOException {
		write(file, text, () -> {
		});
	}

	/** Writes as {@link #write(Path, String)}, running {@code lastLook} once the text is on disk, just before the rename. */
	public static void write(Path file, String text, LastLook lastLook) throws IOException {
		Path folder = file.toAbsolutePath().getParent();
		Path temporary = folder.resolve("." + file.getFileName() + "." + UUID.randomUUID() + ".tmp");
		try {
			Files.writeString(temporary, text, StandardCharsets.UTF_8, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE);
			PosixFileAttributeView permissions = Files.getFileAttributeView(temporary, PosixFileAttributeView.class);
			if (permissions != null && Files.exists(file)) {
				permissions.setPermissions(Files.getPosixFilePermissions(file));
			}
			WritePause.here();
			lastLook.beforeReplacing();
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
