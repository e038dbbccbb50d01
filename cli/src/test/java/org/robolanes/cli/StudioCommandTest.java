package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** {@code robolanes studio} refuses, with a sentence, what it cannot open (the editor itself is tested in Chromium). */
class StudioCommandTest {

	@Test
	void theStudioRefusesWhatItCannotOpen() {
		CommandLine missing = CommandLine.run("studio", "no/such/folder");
		assertEquals(Main.USAGE, missing.exitCode());
		assertTrue(missing.err().contains("no/such/folder: no such file or folder."), missing.err());
		CommandLine port = CommandLine.run("studio", "--port", "99999", "examples");
		assertEquals(Main.USAGE, port.exitCode());
		assertTrue(port.err().contains("--port needs a port number from 0 (any free port) to 65535."), port.err());
		CommandLine robotClass = CommandLine.run("studio", "examples/vacuum/vacuum.robotclass");
		assertEquals(Main.USAGE, robotClass.exitCode());
		assertTrue(robotClass.err().contains("the studio opens sequences (.lanes files) or folders of them"), robotClass.err());
	}
}
