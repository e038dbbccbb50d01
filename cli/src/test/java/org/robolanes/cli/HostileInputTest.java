package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.SocketTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import java.util.stream.Collectors;
import java.util.stream.IntStream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files written to break the tool: they get a diagnostic at their place ({@code file:line:col}), never
 * a stack overflow, a stack trace or a look at anything they point to. Each one goes through every
 * command that reads a sequence.
 */
class HostileInputTest {

	@TempDir
	Path folder;

	@BeforeEach
	void robotClassBeside() throws IOException {
		Files.copy(Path.of("examples/service-robot/service-robot.robotclass"), folder.resolve("service-robot.robotclass"));
	}

	@Test
	void anImportedXmiFileIsNeverReadSoItsExternalEntitiesNeverResolve() throws IOException {
		Files.writeString(folder.resolve("secret.txt"), "Leaked");
		Files.writeString(folder.resolve("evil.xmi"), """
				<?xml version="1.0"?>
				<!DOCTYPE r [ <!ENTITY x SYSTEM "%s"> ]>
				<robolanes:RobotClass xmlns:xmi="http://www.omg.org/XMI" xmi:version="2.0"
				    xmlns:robolanes="http://www.robolanes.org/robolanes/1.0"><name>&x;</name></robolanes:RobotClass>
				""".formatted(folder.resolve("secret.txt").toUri()));
		Path sequence = write("xxe.lanes", "import \"evil.xmi\"\nsequence S for Leaked {\n}\n");
		assertRefusedEverywhere(sequence, sequence + ":1:8: error: Only robot classes can be imported; 'evil.xmi' is not a .robotclass file. [unknown-reference]");
	}

	@Test
	void anImportedUrlIsNeverFetched() throws IOException {
		try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
			String url = "http://127.0.0.1:" + server.getLocalPort() + "/x.robotclass";
			Path sequence = write("remote.lanes", "import \"" + url + "\"\nsequence S for ServiceRobot {\n}\n");
			assertRefusedEverywhere(sequence, sequence + ":1:8: error: Imports name files relative to this one; '" + url + "' is not such a file. [unknown-reference]");
			server.setSoTimeout(200);
			assertThrows(server);
		}
	}

	@Test
	void structLiteralsNestedThousandsDeepAreRefusedWhereTheyGoTooDeep() throws IOException {
		int depth = 5000;
		Path sequence = write("deep.lanes", "sequence S for ServiceRobot {\n  var v: Vector3 = " + "{ x: ".repeat(depth) + "1.0" + " }".repeat(depth) + "\n}\n");
		// The sequence's own brace is the first level, so the 64th struct brace goes too deep:
		// "  var v: Vector3 = " is 19 characters, each "{ x: " 5 more.
		assertRefusedEverywhere(sequence, sequence + ":2:" + (20 + 63 * 5)
				+ ": error: This is nested more than 64 levels deep, which RoboLanes does not read; nest it less deeply. [syntax-error]");
	}

	@Test
	void chainsOfThousandsOfFieldAccessesAreRefused() throws IOException {
		Path sequence = write("chain.lanes", "sequence S for ServiceRobot {\n  var v: Vector3\n  var f: float = v" + ".x".repeat(20_000) + "\n}\n");
		assertRefusedEverywhere(sequence, sequence + ":3:" + (19 + 63 * 2)
				+ ": error: This chain has more than 64 '.'-separated parts, which RoboLanes does not read; shorten it. [syntax-error]");
	}

	@Test
	void enormousNamesAndFilesAreRefused() throws IOException {
		Path name = write("name.lanes", "sequence " + "S".repeat(300) + " for ServiceRobot {\n}\n");
		assertRefusedEverywhere(name, name + ":1:10: error: This name has 300 characters; names have at most 255. [syntax-error]");
		// 16 million characters hold about 180,000 actions (bench/validate reads 100,000 in 8.8 MB).
		Path huge = write("huge.lanes", "sequence S for ServiceRobot {\n" + "// padding\n".repeat(1_500_000) + "}\n");
		assertRefusedEverywhere(huge, huge + ":1:1: error: This file has 16500032 characters; RoboLanes reads files of at most 16000000 characters. [syntax-error]");
	}

	@Test
	void enormousNumbersSayWhatFits() throws IOException {
		Path sequence = write("numbers.lanes", "sequence S for ServiceRobot repeat " + "9".repeat(100_000) + " times {\n  var f: float = " + "9".repeat(5000) + ".5\n}\n");
		CommandLine result = CommandLine.run("validate", sequence.toString());
		assertEquals(sequence + ":1:36: error: The number 999999999999…(100000 characters) does not fit in an int (from -2147483648 to 2147483647). [syntax-error]\n"
				+ sequence + ":2:18: error: The number 999999999999…(5002 characters) is too large for a float. [syntax-error]\n"
				+ "2 errors, 0 warnings, 0 infos in 1 file.\n", result.out());
	}

	/** Found by LanguagesFuzzTest: Xtext read past the text for a syntax error at the end of a file ending in a lone CR. */
	@Test
	void aSyntaxErrorAtTheEndOfAFileEndingInACarriageReturnIsReported() throws IOException {
		Path sequence = write("cr.lanes", "sequence S for ServiceRobot {\r");
		assertRefusedEverywhere(sequence, sequence + ":1:30: error: the file ends too early: expecting '}' [syntax-error]");
		Path robotClass = write("cr.robotclass", "robot class R\rresource A {\r");
		CommandLine validate = CommandLine.run("validate", robotClass.toString());
		assertEquals(Main.MODEL_ERRORS, validate.exitCode(), validate.err());
		assertEquals("", validate.err());
	}

	@Test
	void longDependencyChainsAndAfterListsAreCheckedSimulatedAndGenerated() throws IOException {
		int actions = 2000;
		String chain = IntStream.range(1, actions).mapToObj(i -> "  a" + i + ": LeftArm.OpenGripper() after a" + (i - 1) + "\n").collect(Collectors.joining());
		String everything = IntStream.range(0, actions).mapToObj(i -> "a" + i).collect(Collectors.joining(", "));
		Path sequence = write("long.lanes", "sequence S for ServiceRobot {\n  a0: LeftArm.OpenGripper()\n" + chain + "  z: LeftArm.OpenGripper() after " + everything + "\n}\n");
		CommandLine validate = CommandLine.run("validate", sequence.toString());
		assertEquals(Main.OK, validate.exitCode(), validate.err());
		assertTrue(validate.out().endsWith("0 errors, 0 warnings, " + (actions - 1) + " infos in 1 file.\n"), "every redundant 'after' noted");
		CommandLine simulate = CommandLine.run("simulate", sequence.toString());
		assertEquals(Main.OK, simulate.exitCode(), simulate.err());
		assertTrue(simulate.out().startsWith("S: 1000.5 s,"), simulate.out().lines().findFirst().orElse(""));
		CommandLine generate = CommandLine.run("generate", sequence.toString(), "--target", "python", "-o", folder.resolve("out").toString());
		assertEquals(Main.OK, generate.exitCode(), generate.err());
	}

	@Test
	void theLimitsHoldOnThreadsWithTheDefaultStackAsTheStudioServerUses() throws Exception {
		Path sequence = write("deep.lanes", "sequence S for ServiceRobot {\n  var v: Vector3 = " + "{ x: ".repeat(63) + "1.0" + " }".repeat(63) + "\n}\n");
		AtomicReference<CommandLine> result = new AtomicReference<>();
		Thread worker = new Thread(null, () -> result.set(CommandLine.run("validate", sequence.toString())), "default stack", 1 << 20);
		worker.start();
		worker.join();
		assertEquals(Main.MODEL_ERRORS, result.get().exitCode(), result.get().err());
		assertTrue(result.get().out().contains("[type-mismatch]"), "the deepest nesting allowed is read and checked: " + result.get().out());
		assertEquals("", result.get().err());
	}

	private Path write(String name, String text) throws IOException {
		return Files.writeString(folder.resolve(name), text);
	}

	/** validate prints the diagnostic; generate and simulate refuse with it; nobody crashes. */
	private void assertRefusedEverywhere(Path sequence, String diagnostic) {
		CommandLine validate = CommandLine.run("validate", sequence.toString());
		assertEquals(Main.MODEL_ERRORS, validate.exitCode(), validate.out() + validate.err());
		assertEquals(diagnostic, validate.out().lines().findFirst().orElse(""));
		assertEquals("", validate.err());
		for (String[] command : new String[][] { { "generate", sequence.toString(), "--target", "python", "-o", folder.resolve("out").toString() },
				{ "simulate", sequence.toString() } }) {
			CommandLine result = CommandLine.run(command);
			assertEquals(Main.MODEL_ERRORS, result.exitCode(), result.out() + result.err());
			assertEquals(diagnostic, result.out().lines().findFirst().orElse(""));
			assertTrue(result.err().contains(sequence + " has errors; fix them first."), result.err());
		}
		assertFalse(Files.exists(folder.resolve("out")));
	}

	private static void assertThrows(ServerSocket server) throws IOException {
		try {
			server.accept().close();
			throw new AssertionError("RoboLanes connected to the imported URL");
		} catch (SocketTimeoutException nobodyCame) {
			// as it should be
		}
	}
}
