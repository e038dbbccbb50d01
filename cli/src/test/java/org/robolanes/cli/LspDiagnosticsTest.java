package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

import org.eclipse.lsp4j.Diagnostic;
import org.eclipse.lsp4j.DiagnosticSeverity;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;

/**
 * An editor gets, for every shipped example, exactly the diagnostics {@code robolanes validate}
 * prints: the same messages, positions (0-based in LSP), severities, with the issue code as the
 * diagnostic's code. For the broken examples that is also their checked-in {@code .expected} output.
 */
class LspDiagnosticsTest {

	@TempDir
	static Path workspace;

	/** What the command line reports for each example of the workspace, as {@link #rendered} lines. */
	private static final Map<String, List<String>> COMMAND_LINE = new TreeMap<>();

	private static EditorSession editor;

	static Stream<String> examples() throws IOException {
		try (Stream<Path> files = Files.walk(Path.of("examples"))) {
			return files.filter(file -> ModelFiles.EXTENSIONS.contains(ModelFiles.extensionOf(file)))
					.map(file -> Path.of("examples").relativize(file).toString()).sorted().toList().stream();
		}
	}

	@BeforeAll
	static void validateOnTheCommandLineThenStartTheServer() throws Exception {
		EditorSession.copyOfExamples(workspace);
		// The command line first: it registers its plain languages once per process, and the server
		// registers its IDE setups when it starts, so neither replaces the other's while in use.
		for (String example : examples().toList()) {
			CommandLine result = CommandLine.run("validate", "--format", "json", workspace.resolve(example).toString());
			COMMAND_LINE.put(example, JsonParser.parseString(result.out()).getAsJsonArray().asList().stream()
					.map(LspDiagnosticsTest::rendered).sorted().toList());
		}
		editor = EditorSession.open(workspace);
	}

	@AfterAll
	static void stopTheServer() throws Exception {
		editor.close();
	}

	@ParameterizedTest
	@MethodSource("examples")
	void anOpenedExampleGetsTheDiagnosticsOfTheCommandLine(String example) throws Exception {
		List<String> overLsp = editor.openAndAwaitDiagnostics(workspace.resolve(example)).stream().map(LspDiagnosticsTest::rendered).sorted()
				.toList();
		assertEquals(COMMAND_LINE.get(example), overLsp);
		Path expected = Path.of("examples", example + ".expected");
		if (Files.exists(expected)) {
			List<String> expectedLines = Files.readAllLines(expected).stream().filter(line -> line.startsWith("examples/"))
					.map(line -> line.substring(line.indexOf(':') + 1)).sorted().toList();
			assertEquals(expectedLines, overLsp.stream().map(line -> line.replaceFirst("-\\d+:\\d+", "")).toList());
		}
	}

	/** {@code line:column-endLine:endColumn: severity: message [code]}, counted from 1 as the command line does. */
	private static String rendered(Diagnostic diagnostic) {
		return (diagnostic.getRange().getStart().getLine() + 1) + ":" + (diagnostic.getRange().getStart().getCharacter() + 1) + "-"
				+ (diagnostic.getRange().getEnd().getLine() + 1) + ":" + (diagnostic.getRange().getEnd().getCharacter() + 1) + ": "
				+ severity(diagnostic.getSeverity()) + ": " + diagnostic.getMessage().getLeft() + " [" + diagnostic.getCode().getLeft() + "]";
	}

	private static String rendered(JsonElement element) {
		JsonObject diagnostic = element.getAsJsonObject();
		return diagnostic.get("line").getAsInt() + ":" + diagnostic.get("column").getAsInt() + "-" + diagnostic.get("endLine").getAsInt()
				+ ":" + diagnostic.get("endColumn").getAsInt() + ": " + diagnostic.get("severity").getAsString() + ": "
				+ diagnostic.get("message").getAsString() + " [" + diagnostic.get("code").getAsString() + "]";
	}

	private static String severity(DiagnosticSeverity severity) {
		return switch (severity) {
			case Error -> "error";
			case Warning -> "warning";
			case Information -> "info";
			case Hint -> "hint";
		};
	}
}
