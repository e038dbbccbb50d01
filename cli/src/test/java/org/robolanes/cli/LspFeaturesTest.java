package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.robolanes.cli.EditorSession.document;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;

import org.eclipse.lsp4j.CodeAction;
import org.eclipse.lsp4j.CodeActionContext;
import org.eclipse.lsp4j.CodeActionParams;
import org.eclipse.lsp4j.CompletionItem;
import org.eclipse.lsp4j.CompletionParams;
import org.eclipse.lsp4j.DefinitionParams;
import org.eclipse.lsp4j.DocumentFormattingParams;
import org.eclipse.lsp4j.DocumentSymbol;
import org.eclipse.lsp4j.DocumentSymbolParams;
import org.eclipse.lsp4j.FormattingOptions;
import org.eclipse.lsp4j.HoverParams;
import org.eclipse.lsp4j.Location;
import org.eclipse.lsp4j.Position;
import org.eclipse.lsp4j.SemanticTokensParams;
import org.eclipse.lsp4j.SignatureHelp;
import org.eclipse.lsp4j.SignatureHelpParams;
import org.eclipse.lsp4j.SignatureInformation;
import org.eclipse.lsp4j.TextEdit;
import org.eclipse.lsp4j.jsonrpc.messages.Either;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * What an editor connected to {@code robolanes lsp} shows on the shipped service-robot example:
 * completions and signatures at given positions (written {@code |} in the text), hover texts, where
 * "go to definition" leads, the outline, the formatted text, the colouring and the quick fixes.
 */
class LspFeaturesTest {

	@TempDir
	static Path workspace;

	private static EditorSession editor;
	private static Path robotClass;
	private static Path grasp;

	@BeforeAll
	static void openTheServiceRobot() throws Exception {
		EditorSession.copyOfExamples(workspace);
		editor = EditorSession.open(workspace);
		robotClass = workspace.resolve("service-robot/service-robot.robotclass");
		grasp = workspace.resolve("service-robot/grasp.lanes");
		assertEquals(List.of(), editor.openAndAwaitDiagnostics(robotClass));
		assertEquals(List.of(), editor.openAndAwaitDiagnostics(grasp));
	}

	@AfterAll
	static void stopTheServer() throws Exception {
		editor.close();
	}

	@Test
	void anActionIsCompletedResourceFirstThenTheResourcesActionsWithTheirSignatures() throws Exception {
		assertEquals(List.of("Base (MoveTo(target: Vector3): bool)", "Head (Capture(): string)",
				"LeftArm (MoveManipulator(targetPose: Vector3, orientation: Vector3): string, OpenGripper(), CloseGripper())"),
				completions("    a: |"));
		assertEquals(List.of("CloseGripper (CloseGripper())", "MoveManipulator (MoveManipulator(targetPose: Vector3, orientation: Vector3): string)",
				"OpenGripper (OpenGripper())"), completions("    a: LeftArm.|"));
		assertEquals(List.of("LeftArm.OpenGripper"), insertedTexts("    a: LeftArm.Op|"));
	}

	@Test
	void aValueIsOfferedTheVariablesAndFieldsOfItsType() throws Exception {
		assertEquals(List.of("cup (Variable)", "down (Variable)"), completions("    a: Base.MoveTo(target = |)"));
		assertEquals(List.of("x (Field)", "y (Field)", "z (Field)"), completions("    a: Base.MoveTo(target = { x: cup.| })"));
		assertEquals(List.of(), completions("    a: Base.MoveTo(target = cup.|)"));
		// An initial value is a constant: no variables, and of the literals those of its type.
		assertEquals(List.of("false", "true"), completions(workspace.resolve("service-robot/scratch.lanes"),
				Files.readString(grasp).replace("    var status", "    var flag: bool = |\n    var status")));
	}

	@Test
	void aResultIsOfferedTheVariablesThatCanHoldIt() throws Exception {
		assertEquals(List.of("arrived (Variable)"), completions("    a: Base.MoveTo(target = cup) -> |"));
		assertEquals(List.of("status (Variable)"), completions("    a: Head.Capture() -> |"));
	}

	@Test
	void anArgumentIsOfferedTheParametersNotYetBound() throws Exception {
		assertEquals(List.of("orientation (Parameter)"), completions("    a: LeftArm.MoveManipulator(targetPose = cup, |)"));
	}

	@Test
	void keywordsAreOfferedWhereTheyMayStand() throws Exception {
		List<String> afterACall = completions("    a: Head.Capture() |");
		assertTrue(afterACall.contains("after"), afterACall.toString());
		List<String> beforeTheVariables = completions(workspace.resolve("service-robot/scratch.lanes"),
				Files.readString(grasp).replace("    var cup", "    |\n    var cup"));
		assertTrue(beforeTheVariables.contains("var"), beforeTheVariables.toString());
	}

	@Test
	void whileArgumentsAreTypedTheCalledSignatureShowsWithTheParameterAtHand() throws Exception {
		String manipulator = "LeftArm.MoveManipulator(targetPose: Vector3, orientation: Vector3): string";
		assertEquals(manipulator + " [orientation: Vector3]", signature("    a: LeftArm.MoveManipulator(targetPose = cup, |)"));
		assertEquals(manipulator + " [targetPose: Vector3]", signature("    a: LeftArm.MoveManipulator(orientation = down, targetPose = c|)"));
		assertEquals("Base.MoveTo(target: Vector3): bool [target: Vector3]", signature("    a: Base.MoveTo(|"));
		assertEquals("", signature("    a: Base.Mo|veTo(target = cup)"));
		assertEquals("", signature("    a: Base.MoveTo(target = cup) -> |"));
	}

	@Test
	void theFixAMessageNamesIsOfferedAndWritesOnlyThatChange() throws Exception {
		assertFixed("broken/unordered-on-resource.lanes", "Add 'after first' to 'second'", "second: Arm.Drop()", "second: Arm.Drop() after first");
		assertFixed("broken/data-race.lanes", "Add 'after next' to 'again'", "y: 0.0 }) after drop", "y: 0.0 }) after drop, next");
		assertFixed("broken/redundant-dependency.lanes", "Remove 'after stop' from 'drop'", "Arm.Drop() after stop, look", "Arm.Drop() after look");
	}

	@Test
	void aFixExtendsTheAfterListWhereverTheDurationIsWritten() throws Exception {
		Files.writeString(workspace.resolve("broken/timed.lanes"), """
				sequence Timed for Workshop {
				    stop:   Base.Stop()
				    first:  Arm.Drop()
				    second: Arm.Drop() after stop duration 2 s
				}
				""");
		assertFixed("broken/timed.lanes", "Add 'after first' to 'second'", "after stop duration 2 s", "after stop, first duration 2 s");
	}

	/** Asks for the fixes of the file's first diagnostic, applies the one titled so, and compares with the text expected. */
	private static void assertFixed(String example, String title, String before, String after) throws Exception {
		Path file = workspace.resolve(example);
		String text = Files.readString(file);
		List<org.eclipse.lsp4j.Diagnostic> diagnostics = editor.openAndAwaitDiagnostics(file);
		List<CodeAction> fixes = editor.server().getTextDocumentService()
				.codeAction(new CodeActionParams(document(file), diagnostics.get(0).getRange(), new CodeActionContext(diagnostics.subList(0, 1))))
				.get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS).stream().map(Either::getRight).toList();
		assertEquals(List.of(title), fixes.stream().map(CodeAction::getTitle).toList());
		Map<String, List<TextEdit>> changes = fixes.get(0).getEdit().getChanges();
		assertEquals(Set.of(EditorSession.uri(file)), changes.keySet());
		assertEquals(text.replace(before, after), applied(text, changes.get(EditorSession.uri(file))));
		editor.close(file);
	}

	@Test
	void aDurationIsOfferedItsUnits() throws Exception {
		assertEquals(List.of("min", "ms", "s"), completions("    a: Head.Capture() duration 2 |"));
	}

	@Test
	void aRobotClassParameterIsOfferedItsTypes() throws Exception {
		Path scratch = workspace.resolve("service-robot/scratch.robotclass");
		String text = Files.readString(robotClass).replace("action OpenGripper()", "action OpenGripper(width: |)");
		assertEquals(List.of("Vector3 (StructType)", "bool (PrimitiveType)", "float (PrimitiveType)", "int (PrimitiveType)",
				"string (PrimitiveType)"), completions(scratch, text));
	}

	@Test
	void hoversShowAVariablesTypeAndAnActionsSignature() throws Exception {
		String text = Files.readString(grasp);
		assertEquals("```\nvar cup: Vector3 = {x: 1.2, y: 0.4, z: 0.8}\n```", hover(grasp, text, "target = c|up"));
		assertEquals("```\nBase.MoveTo(target: Vector3): bool duration 2 .. 6 s\n// never at the same time as LeftArm.MoveManipulator\n```",
				hover(grasp, text, "Base.Mo|veTo"));
		assertEquals("```\napproach: Base.MoveTo(target = cup) -> arrived\n// calls Base.MoveTo(target: Vector3): bool duration 2 .. 6 s\n```",
				hover(grasp, text, "appr|oach:"));
		String timed = text.replace("-> arrived\n", "-> arrived duration 3 s\n");
		Path scratch = workspace.resolve("service-robot/timed.lanes");
		Files.writeString(scratch, timed);
		editor.openAndAwaitDiagnostics(scratch, timed);
		assertEquals("```\napproach: Base.MoveTo(target = cup) -> arrived duration 3 s\n// calls Base.MoveTo(target: Vector3): bool duration 2 .. 6 s\n```",
				hover(scratch, timed, "appr|oach:"));
		editor.close(scratch);
		Path untimed = workspace.resolve("broken/invalid-repeat.lanes");
		editor.openAndAwaitDiagnostics(untimed);
		assertEquals("```\nhalt: Base.Stop()\n// calls Base.Stop()\n// no duration declared: timing assumes 1 s\n```",
				hover(untimed, Files.readString(untimed), "ha|lt:"));
		editor.close(untimed);
		assertEquals("```\n// parameter of LeftArm.MoveManipulator(targetPose: Vector3, orientation: Vector3): string\norientation: Vector3\n```",
				hover(grasp, text, "orient|ation = down"));
		assertEquals("```\nresource Head {\n    action Capture(): string duration 200 ms\n}\n```", hover(robotClass, Files.readString(robotClass), "resource He|ad"));
	}

	@Test
	void goToDefinitionLeadsFromACallToTheActionInTheRobotClass() throws Exception {
		String text = Files.readString(grasp);
		assertEquals(List.of(EditorSession.uri(robotClass) + " 10:12-10:18"), definitions(grasp, text, "Base.Mo|veTo"));
		assertEquals(List.of(EditorSession.uri(grasp) + " 5:9-5:16"), definitions(grasp, text, "-> arr|ived"));
		assertEquals(List.of(EditorSession.uri(grasp) + " 8:5-8:13"), definitions(grasp, text, "after appr|oach"));
	}

	@Test
	void theOutlineShowsVariablesAndActionsOfTheSequence() throws Exception {
		assertEquals(List.of("Module GraspCup (for ServiceRobot)",
				"  Variable cup (Vector3)", "  Variable down (Vector3)", "  Variable arrived (bool)", "  Variable status (string)",
				"  Function approach (Base.MoveTo(target = cup) -> arrived)", "  Function open (LeftArm.OpenGripper())",
				"  Function reach (LeftArm.MoveManipulator(targetPose = cup, orientation = down) -> status)",
				"  Function grasp (LeftArm.CloseGripper())"), outline(grasp));
	}

	@Test
	void theOutlineShowsStructsResourcesAndActionsOfTheRobotClass() throws Exception {
		assertEquals(List.of("Class ServiceRobot", "  Struct Vector3", "    Field x (float)", "    Field y (float)", "    Field z (float)",
				"  Interface Base", "    Method MoveTo ((target: Vector3): bool, 2 .. 6 s)", "  Interface Head", "    Method Capture ((): string, 200 ms)",
				"  Interface LeftArm", "    Method MoveManipulator ((targetPose: Vector3, orientation: Vector3): string, 1.5 .. 4 s)",
				"    Method OpenGripper ((), 500 ms)", "    Method CloseGripper ((), 500 ms)"), outline(robotClass));
	}

	@Test
	void formattingLaysOutASequenceAsTheExamplesAreWritten() throws Exception {
		String written = Files.readString(grasp);
		String comment = written.substring(0, written.indexOf('\n') + 1);
		String untidy = comment + written.substring(comment.length()).replace("    var", "var").replace(" = ", "=").replace(", ", " ,")
				.replace("{ ", "{").replace(" -> ", "->").replace("    grasp:    ", "grasp:    ");
		Path scratch = workspace.resolve("service-robot/untidy.lanes");
		Files.writeString(scratch, untidy);
		assertEquals(written, formatted(scratch, untidy));
	}

	@Test
	void formattingLaysOutARobotClassAsTheExamplesAreWritten() throws Exception {
		String written = Files.readString(robotClass);
		String untidy = written.replace("\n    ", "\n").replace("x: float", "x :float").replace(", orientation", " ,orientation")
				.replace("duration 500 ms", "duration   500ms").replace("(target: Vector3)", "( target: Vector3 )").replace("}\nresource", "} resource");
		Path scratch = workspace.resolve("service-robot/untidy.robotclass");
		Files.writeString(scratch, untidy.replace("ServiceRobot", "UntidyRobot"));
		assertEquals(written.replace("ServiceRobot", "UntidyRobot"), formatted(scratch, untidy.replace("ServiceRobot", "UntidyRobot")));
	}

	@Test
	void formattingAFileWithWindowsLineEndsKeepsThem() throws Exception {
		String written = Files.readString(robotClass).replace("ServiceRobot", "WindowsRobot").replace("\n", "\r\n");
		Path scratch = workspace.resolve("service-robot/windows.robotclass");
		String untidy = written.replace("\r\n    ", "\r\n").replace("}\r\nresource", "} resource");
		Files.writeString(scratch, untidy);
		assertEquals(written, formatted(scratch, untidy));
	}

	@ParameterizedTest
	@MethodSource("org.robolanes.cli.LspDiagnosticsTest#examples")
	void formattingAShippedExampleChangesNothing(String example) throws Exception {
		Path file = workspace.resolve(example);
		assertEquals(Files.readString(file), formatted(file, Files.readString(file)));
	}

	/** The text as formatting leaves it, with an editor's usual options (four spaces). */
	private static String formatted(Path file, String text) throws Exception {
		editor.openAndAwaitDiagnostics(file, text);
		try {
			List<? extends TextEdit> edits = editor.server().getTextDocumentService()
					.formatting(new DocumentFormattingParams(document(file), new FormattingOptions(4, true)))
					.get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS);
			return applied(text, edits);
		} finally {
			editor.close(file);
		}
	}

	@Test
	void namesAreColouredByWhatTheyStandFor() throws Exception {
		List<String> tokens = colouring(grasp, Files.readString(grasp));
		// Lines 1 to 3 and 8 to 10: the comment, the sequence's head, cup's declaration, three actions.
		assertTrue(tokens.containsAll(List.of("1:1 comment", "2:1 keyword", "2:10 namespace+declaration", "2:19 keyword", "2:23 class",
				"3:5 keyword", "3:9 variable+declaration", "3:14 struct", "3:26 property", "3:29 number", "5:18 type",
				"8:5 function+declaration", "8:15 interface", "8:20 method", "8:27 parameter", "8:36 variable", "8:44 variable",
				"10:87 keyword", "10:93 function")), String.join("\n", tokens));
		assertTrue(!tokens.contains("3:30 number"), "1.2 is one number");
	}

	@Test
	void durationsAreColouredAsNumbersAndUnits() throws Exception {
		// Line 17: "    action MoveManipulator(...): string duration 1.5 .. 4 s"
		List<String> tokens = colouring(robotClass, Files.readString(robotClass));
		assertTrue(tokens.containsAll(List.of("17:79 keyword", "17:88 number", "17:95 number", "17:97 enumMember", "13:39 number",
				"13:43 enumMember")), String.join("\n", tokens));
		assertTrue(!tokens.contains("17:90 number"), "1.5 is one number");
	}

	@ParameterizedTest
	@MethodSource("org.robolanes.cli.LspDiagnosticsTest#examples")
	void everyExampleIsColouredAndOutlinedEvenWhenBroken(String example) throws Exception {
		Path file = workspace.resolve(example);
		editor.openAndAwaitDiagnostics(file);
		List<String> tokens = colouring(file, Files.readString(file));
		assertTrue(tokens.get(0).matches("1:1 (comment|keyword)"), tokens.toString());
		assertTrue(outline(file).get(0).matches("(Module|Class) \\w+.*"), outline(file).toString());
		assertTrue(!editor.err().contains("ERROR"), editor.err());
		editor.close(file);
	}

	/** The completions where {@code |} stands in a line added to a copy of the grasp sequence. */
	private static List<String> completions(String line) throws Exception {
		String text = Files.readString(grasp).replace("    grasp:", line + "\n    grasp:");
		return completions(workspace.resolve("service-robot/scratch.lanes"), text);
	}

	/** {@code label (detail)} of each completion where {@code |} stands in {@code text}, sorted. */
	private static List<String> completions(Path file, String text) throws Exception {
		return completionItems(file, text).stream().map(item -> item.getLabel() + (item.getDetail() == null ? "" : " (" + item.getDetail() + ")"))
				.sorted().toList();
	}

	private static List<String> insertedTexts(String line) throws Exception {
		String text = Files.readString(grasp).replace("    grasp:", line + "\n    grasp:");
		return completionItems(workspace.resolve("service-robot/scratch.lanes"), text).stream().map(item -> item.getTextEdit().getLeft().getNewText())
				.sorted().toList();
	}

	private static List<CompletionItem> completionItems(Path file, String text) throws Exception {
		return atCursor(file, text, position -> editor.server().getTextDocumentService().completion(new CompletionParams(document(file), position))
				.get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS).getRight().getItems());
	}

	/** Opens the file with {@code text} where {@code |} marks the cursor, asks at the cursor, and closes it. */
	private static <T> T atCursor(Path file, String text, Request<T> request) throws Exception {
		Position position = positionOf(text, text.indexOf('|'));
		String withoutCursor = text.replace("|", "");
		Files.writeString(file, withoutCursor);
		editor.openAndAwaitDiagnostics(file, withoutCursor);
		try {
			return request.at(position);
		} finally {
			editor.close(file);
		}
	}

	private interface Request<T> {
		T at(Position position) throws Exception;
	}

	/** {@code signature [active parameter]} where {@code |} stands in a line added to the grasp sequence; empty if none. */
	private static String signature(String line) throws Exception {
		String text = Files.readString(grasp).replace("    grasp:", line + "\n    grasp:");
		Path file = workspace.resolve("service-robot/scratch.lanes");
		SignatureHelp help = atCursor(file, text, position -> editor.server().getTextDocumentService()
				.signatureHelp(new SignatureHelpParams(document(file), position)).get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS));
		if (help.getSignatures().isEmpty()) {
			return "";
		}
		SignatureInformation shown = help.getSignatures().get(help.getActiveSignature());
		return shown.getLabel() + " [" + shown.getParameters().get(help.getActiveParameter()).getLabel().getLeft() + "]";
	}

	/** The hover where {@code |} stands in {@code marked}, which occurs in the file's text. */
	private static String hover(Path file, String text, String marked) throws Exception {
		return editor.server().getTextDocumentService().hover(new HoverParams(document(file), positionOf(text, marked)))
				.get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS).getContents().getRight().getValue();
	}

	/** {@code uri line:column-line:column} (from 1) of each definition where {@code |} stands. */
	private static List<String> definitions(Path file, String text, String marked) throws Exception {
		List<? extends Location> locations = editor.server().getTextDocumentService()
				.definition(new DefinitionParams(document(file), positionOf(text, marked))).get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS)
				.getLeft();
		return locations.stream().map(location -> location.getUri() + " " + (location.getRange().getStart().getLine() + 1) + ":"
				+ (location.getRange().getStart().getCharacter() + 1) + "-" + (location.getRange().getEnd().getLine() + 1) + ":"
				+ (location.getRange().getEnd().getCharacter() + 1)).toList();
	}

	/** The outline, one {@code kind name (detail)} line per symbol, indented by depth. */
	private static List<String> outline(Path file) throws Exception {
		List<String> lines = new ArrayList<>();
		editor.server().getTextDocumentService().documentSymbol(new DocumentSymbolParams(document(file)))
				.get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS).forEach(symbol -> addOutline(symbol.getRight(), "", lines));
		return lines;
	}

	private static void addOutline(DocumentSymbol symbol, String indent, List<String> lines) {
		lines.add(indent + symbol.getKind() + " " + symbol.getName() + (symbol.getDetail() == null || symbol.getDetail().isEmpty() ? ""
				: " (" + symbol.getDetail() + ")"));
		symbol.getChildren().stream().sorted(Comparator.comparing(child -> child.getRange().getStart().getLine()))
				.forEach(child -> addOutline(child, indent + "  ", lines));
	}

	/** The semantic tokens as {@code line:column type[+modifier...]}, counted from 1. */
	private static List<String> colouring(Path file, String text) throws Exception {
		var legend = editor.initialized().getCapabilities().getSemanticTokensProvider().getLegend();
		List<Integer> data = editor.server().getTextDocumentService().semanticTokensFull(new SemanticTokensParams(document(file)))
				.get(EditorSession.TIMEOUT_SECONDS, TimeUnit.SECONDS).getData();
		List<String> tokens = new ArrayList<>();
		int line = 0;
		int character = 0;
		for (int i = 0; i < data.size(); i += 5) {
			character = data.get(i) == 0 ? character + data.get(i + 1) : data.get(i + 1);
			line += data.get(i);
			StringBuilder token = new StringBuilder((line + 1) + ":" + (character + 1) + " " + legend.getTokenTypes().get(data.get(i + 3)));
			for (int bit = 0; bit < legend.getTokenModifiers().size(); bit++) {
				if ((data.get(i + 4) & (1 << bit)) != 0) {
					token.append('+').append(legend.getTokenModifiers().get(bit));
				}
			}
			tokens.add(token.toString());
		}
		return tokens;
	}

	/** Where {@code |} stands in {@code marked}, at its first occurrence in {@code text} (with {@code |} taken out). */
	private static Position positionOf(String text, String marked) {
		int occurrence = text.indexOf(marked.replace("|", ""));
		assertTrue(occurrence >= 0, "'" + marked + "' is not in the text");
		return positionOf(text, occurrence + marked.indexOf('|'));
	}

	private static Position positionOf(String text, int offset) {
		String before = text.substring(0, offset);
		int line = (int) before.chars().filter(c -> c == '\n').count();
		return new Position(line, offset - (before.lastIndexOf('\n') + 1));
	}

	private static String applied(String text, List<? extends TextEdit> edits) {
		StringBuilder result = new StringBuilder(text);
		edits.stream().sorted(Comparator.comparing((TextEdit edit) -> offsetOf(text, edit.getRange().getStart())).reversed())
				.forEach(edit -> result.replace(offsetOf(text, edit.getRange().getStart()), offsetOf(text, edit.getRange().getEnd()), edit.getNewText()));
		return result.toString();
	}

	private static int offsetOf(String text, Position position) {
		int offset = 0;
		for (int line = 0; line < position.getLine(); line++) {
			offset = text.indexOf('\n', offset) + 1;
		}
		return offset + position.getCharacter();
	}
}
