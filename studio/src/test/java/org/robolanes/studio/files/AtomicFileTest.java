package org.robolanes.studio.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFileTest {

	@TempDir
	Path folder;

	@Test
	void replacesTheTextAndKeepsThePermissions() throws IOException {
		Path file = Files.writeString(folder.resolve("seq.lanes"), "old");
		Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rw-rw-r--"));
		AtomicFile.write(file, "new");
		assertEquals("new", Files.readString(file));
		assertEquals("rw-rw-r--", PosixFilePermissions.toString(Files.getPosixFilePermissions(file)));
		try (var left = Files.list(folder)) {
			assertEquals(1, left.count(), "no temporary file is left behind");
		}
	}

	@Test
	void aNewFileIsReadableByOthersAsUsual() throws IOException {
		Path file = folder.resolve("picture.svg");
		AtomicFile.write(file, "<svg/>");
		assertTrue(PosixFilePermissions.toString(Files.getPosixFilePermissions(file)).startsWith("rw-"), "the owner may read and write it");
		assertTrue(Files.getPosixFilePermissions(file).size() > 2, "not owner-only, as a temporary file would be");
	}

	@Test
	void aMissingFolderFailsWithoutWritingAnything() {
		assertThrows(NoSuchFileException.class, () -> AtomicFile.write(folder.resolve("no/such/file"), "x"));
	}
}
