package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.eclipse.lsp4j.Diagnostic;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** How {@code robolanes lsp} starts and ends, as editors start and end it. */
class LspSessionTest {

	@Test
	void overStandardStreamsAClientThatNamesNoFolderGetsTheFolderTheServerStartedIn(@TempDir Path folder) throws Exception {
		Files.copy(Path.of("examples/vacuum/vacuum.robotclass"), folder.resolve("vacuum.robotclass"));
		Files.copy(Path.of("examples/broken/unknown-reference.lanes"), folder.resolve("unknown-reference.lanes"));
		Files.copy(Path.of("examples/broken/workshop.robotclass"), folder.resolve("workshop.robotclass"));
		try (EditorSession editor = EditorSession.startWithoutFolder(folder)) {
			List<Diagnostic> diagnostics = editor.openAndAwaitDiagnostics(folder.resolve("unknown-reference.lanes"));
			assertEquals(List.of("unknown-reference"), diagnostics.stream().map(d -> d.getCode().getLeft()).distinct().toList(), editor.err());
			assertEquals(Main.OK, editor.shutDown(), editor.err());
		}
	}

	@Test
	void editingARobotClassRevalidatesItsSequences(@TempDir Path workspace) throws Exception {
		EditorSession.copyOfExamples(workspace);
		Path robotClass = workspace.resolve("service-robot/service-robot.robotclass");
		Path grasp = workspace.resolve("service-robot/grasp.lanes");
		try (EditorSession editor = EditorSession.open(workspace)) {
			assertEquals(List.of(), editor.openAndAwaitDiagnostics(grasp));
			assertEquals(List.of(), editor.openAndAwaitDiagnostics(robotClass));
			String renamed = Files.readString(robotClass).replace("action MoveTo", "action DriveTo");
			List<Diagnostic> diagnostics = editor.changeAndAwaitDiagnostics(robotClass, renamed, 2, grasp, published -> !published.isEmpty());
			assertEquals(List.of("8:15 unknown-reference"), diagnostics.stream()
					.map(d -> (d.getRange().getStart().getLine() + 1) + ":" + (d.getRange().getStart().getCharacter() + 1) + " " + d.getCode().getLeft())
					.toList());
		}
	}

	@Test
	void exitWithoutShutdownEndsTheCommandWithOne(@TempDir Path workspace) throws Exception {
		try (EditorSession editor = EditorSession.open(workspace)) {
			assertEquals(1, editor.exitWithoutShutdown());
		}
	}

	@Test
	void theCommandTakesNoArgumentsButStdio() {
		CommandLine result = CommandLine.run("lsp", "--socket=5007");
		assertEquals(Main.USAGE, result.exitCode());
		assertTrue(result.err().contains("lsp takes no arguments but --stdio"), result.err());
	}
}
