package org.robolanes.studio.launch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Every name a client could send for a file outside the opened folder is refused. */
class StudioWorkspaceTest {

	@TempDir
	Path root;

	private Path workspace;
	private Path outside;

	@BeforeEach
	void folders() throws IOException {
		workspace = Files.createDirectories(root.resolve("workspace"));
		Files.createDirectories(workspace.resolve("lego"));
		Files.writeString(workspace.resolve("lego/drive.lanes"), "sequence Drive for Nxt {\n}\n");
		Files.writeString(workspace.resolve("notes.txt"), "not a sequence");
		outside = Files.createDirectories(root.resolve("outside"));
		Files.writeString(outside.resolve("secret.lanes"), "sequence Secret for Nxt {\n}\n");
		Files.createSymbolicLink(workspace.resolve("link.lanes"), outside.resolve("secret.lanes"));
		Files.createSymbolicLink(workspace.resolve("linked-folder"), outside);
	}

	@Test
	void aSequenceInsideIsOpened() throws IOException {
		assertEquals(Optional.of(workspace.resolve("lego/drive.lanes").toRealPath()), new StudioWorkspace(workspace).resolve("lego/drive.lanes"));
	}

	@ParameterizedTest
	@ValueSource(strings = { "../outside/secret.lanes", "lego/../../outside/secret.lanes", "/etc/passwd", "link.lanes", "linked-folder/secret.lanes",
			"notes.txt", "lego\\drive.lanes", "lego/drive.lanes\0.txt", "", " ", "lego", "missing.lanes" })
	void namesThatLeadOutsideOrToNoSequenceAreRefused(String name) throws IOException {
		assertEquals(Optional.empty(), new StudioWorkspace(workspace).resolve(name), name);
	}

	@Test
	void theFileListShowsNothingFromOutsideEvenThroughLinks() throws IOException {
		List<String> listed = new StudioWorkspace(workspace).sequences();
		assertEquals(List.of("lego/drive.lanes"), listed);
	}

	@Test
	void aSingleFileSessionOpensThatFileOnly() throws IOException {
		Files.writeString(workspace.resolve("lego/other.lanes"), "sequence Other for Nxt {\n}\n");
		StudioWorkspace single = new StudioWorkspace(workspace.resolve("lego/drive.lanes"));
		assertTrue(single.resolve("drive.lanes").isPresent());
		assertEquals(Optional.empty(), single.resolve("other.lanes"));
		assertEquals(List.of("drive.lanes"), single.sequences());
	}
}
