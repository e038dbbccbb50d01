package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The start-up cache's training workload: on the shipped examples, every step gives its usual result. */
class StartupTrainingTest {

	@TempDir
	Path scratch;

	@Test
	void everyStepSucceedsOnTheShippedExamples() throws Exception {
		assertEquals(List.of(), StartupTraining.run(Path.of("examples"), scratch));
	}
}
