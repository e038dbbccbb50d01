package org.robolanes.studio.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.robolanes.files.WritePause;
import org.junit.jupiter.api.io.TempDir;

class AtomicFileTest {

	/** Saves a file in a process of its own, as the studio does: {@code FILE LENGTH} writes that many x. */
	public static void main(String[] args) throws IOException {
		AtomicFile.write(Path.of(args[0]), "x".repeat(Integer.parseInt(args[1])));
	}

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

	@Test
	void aProcessKilledWhileSavingLeavesTheOldFileWhole() throws Exception {
		Path file = Files.writeString(folder.resolve("seq.lanes"), "the old text");
		Path java = Path.of(System.getProperty("java.home"), "bin", "java");
		Process save = new ProcessBuilder(java.toString(), "-D" + WritePause.PROPERTY + "=30000", "-cp", System.getProperty("java.class.path"),
				AtomicFileTest.class.getName(), file.toString(), "1000000").inheritIO().start();
		try {
			long deadline = System.nanoTime() + 60_000_000_000L;
			while (!temporaryFileWritten()) {
				assertTrue(save.isAlive() && System.nanoTime() < deadline, "the save never wrote its temporary file");
				Thread.sleep(20);
			}
		} finally {
			save.destroyForcibly().waitFor();
		}
		assertEquals("the old text", Files.readString(file));
		AtomicFile.write(file, "the next save");
		assertEquals("the next save", Files.readString(file), "the leftover temporary file is in nobody's way");
	}

	private boolean temporaryFileWritten() throws IOException {
		try (Stream<Path> files = Files.list(folder)) {
			return files.anyMatch(f -> f.getFileName().toString().endsWith(".tmp") && f.toFile().length() == 1_000_000);
		}
	}
}
