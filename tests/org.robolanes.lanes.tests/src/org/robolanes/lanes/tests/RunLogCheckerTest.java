package org.robolanes.lanes.tests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;

import org.eclipse.xtext.testing.InjectWith;
import org.eclipse.xtext.testing.extensions.InjectionExtension;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.robolanes.Sequence;
import org.robolanes.analysis.RunLogChecker;

import com.google.inject.Inject;
import com.google.inject.Injector;

/** The run-log checker on hand-written logs: it accepts a correct run and names each kind of violation. */
@ExtendWith(InjectionExtension.class)
@InjectWith(LanesInjectorProvider.class)
class RunLogCheckerTest {

	@Inject
	private Injector injector;

	@TempDir
	Path folder;

	private Sequence figure1;
	private Sequence grasp;

	@BeforeEach
	void setUp() {
		TestWorkspace workspace = new TestWorkspace(folder, injector)
				.file("demo.robotclass", TestWorkspace.read(TestWorkspace.examples().resolve("figure1/paper-demo.robotclass")))
				.file("figure1.lanes", TestWorkspace.read(TestWorkspace.examples().resolve("figure1/figure1.lanes")))
				.file("service-robot.robotclass", ParsingTest.SERVICE_ROBOT).file("grasp.lanes", ParsingTest.GRASP);
		figure1 = workspace.model("figure1.lanes");
		grasp = workspace.model("grasp.lanes");
	}

	/** Figure 1 run right: A, B, C in parallel; D after A and B; E after A, C and D. */
	private static final List<String> FIGURE1_RUN = List.of(
			"# Figure1 seed 1",
			"0.1 START A Alpha 0", "0.2 START B Beta 0", "0.3 START C Gamma 0",
			"5.0 FINISH B Beta 0", "6.0 FINISH A Alpha 0",
			"6.1 START D Alpha 0", "7.0 FINISH C Gamma 0", "9.0 FINISH D Alpha 0",
			"9.1 START E Beta 0", "12.0 FINISH E Beta 0");

	@Test
	void aCorrectRunHasNoViolations() {
		assertEquals(List.of(), RunLogChecker.check(figure1, FIGURE1_RUN, 1));
	}

	@Test
	void anOrJoinIsCaught() {
		// E starts once A finished, without waiting for C and D: "any of", not "all of".
		List<String> orJoin = List.of("0.1 START A Alpha 0", "0.2 START B Beta 0", "0.3 START C Gamma 0", "5.0 FINISH B Beta 0",
				"6.0 FINISH A Alpha 0", "6.1 START D Alpha 0", "6.2 START E Beta 0", "7.0 FINISH C Gamma 0", "9.0 FINISH D Alpha 0",
				"12.0 FINISH E Beta 0");
		List<String> problems = RunLogChecker.check(figure1, orJoin, 1);
		assertEquals(List.of("line 7: E started before its predecessor C finished (line 8), iteration 0",
				"line 7: E started before its predecessor D finished (line 9), iteration 0"), problems);
	}

	@Test
	void twoActionsOverlappingOnOneResourceAreCaught() {
		List<String> overlap = List.of("0.1 START A Alpha 0", "0.2 START B Beta 0", "0.3 START C Gamma 0", "5.0 FINISH B Beta 0",
				"5.5 START D Alpha 0", "6.0 FINISH A Alpha 0", "7.0 FINISH C Gamma 0", "9.0 FINISH D Alpha 0", "9.1 START E Beta 0",
				"12.0 FINISH E Beta 0");
		List<String> problems = RunLogChecker.check(figure1, overlap, 1);
		assertTrue(problems.contains("lines 1-8: A and D overlapped on Alpha"), problems.toString());
	}

	@Test
	void excludedActionsOverlappingAreCaught() {
		// reach (LeftArm.MoveManipulator) must never overlap approach (Base.MoveTo); here it starts early.
		List<String> overlap = List.of("0.1 START approach Base 0", "0.2 START open LeftArm 0", "1.0 FINISH open LeftArm 0",
				"1.1 START reach LeftArm 0", "2.0 FINISH approach Base 0", "3.0 FINISH reach LeftArm 0", "3.1 START grasp LeftArm 0",
				"4.0 FINISH grasp LeftArm 0");
		List<String> problems = RunLogChecker.check(grasp, overlap, 1);
		assertTrue(problems.contains("lines 1-6: approach and reach overlapped, but they must never run at the same time"), problems.toString());
	}

	@Test
	void anIterationStartingBeforeThePreviousFinishedIsCaught() {
		List<String> run = new java.util.ArrayList<>(FIGURE1_RUN.subList(1, FIGURE1_RUN.size() - 1));
		run.add("9.5 START A Alpha 1");
		run.add(FIGURE1_RUN.get(FIGURE1_RUN.size() - 1));
		run.add("13.0 FINISH A Alpha 1");
		run.add("14.0 START B Beta 1");
		List<String> problems = RunLogChecker.check(figure1, run, 2);
		assertTrue(problems.contains("line 13: B started in iteration 1 but never finished"), problems.toString());
		assertTrue(problems.contains("line 10: A of iteration 1 started before iteration 0 finished (line 11)"), problems.toString());
		assertTrue(problems.contains("C ran 0 times in iteration 1, not once"), problems.toString());
	}

	@Test
	void missingRepeatedAndMisplacedRunsAreCaught() {
		List<String> run = List.of("0.1 START A Gamma 0", "1.0 FINISH A Gamma 0", "1.1 START A Alpha 0", "0.3 START C Gamma 0",
				"7.0 FINISH C Gamma 0");
		List<String> problems = RunLogChecker.check(figure1, run, 1);
		assertTrue(problems.contains("line 1: A ran on Gamma, not on its resource Alpha"), problems.toString());
		assertTrue(problems.contains("line 3: A started twice in iteration 0"), problems.toString());
		assertTrue(problems.contains("B ran 0 times in iteration 0, not once"), problems.toString());
	}

	@Test
	void anArgumentThatIsNotTheValueItsVariableHeldIsCaught() {
		List<String> run = List.of("0.1 START approach Base 0", "0.2 ARG approach 0 target {x: 1.2, y: 0.4, z: 0.8}",
				"0.3 START open LeftArm 0", "1.0 FINISH open LeftArm 0", "1.9 RESULT approach 0 true", "2.0 FINISH approach Base 0",
				"2.1 START reach LeftArm 0", "2.2 ARG reach 0 targetPose {x: 9, y: 9, z: 9}", "2.3 ARG reach 0 orientation {x: 0, y: 0, z: -1}",
				"2.9 RESULT reach 0 \"ok\"", "3.0 FINISH reach LeftArm 0", "3.1 START grasp LeftArm 0", "4.0 FINISH grasp LeftArm 0");
		assertEquals(List.of("line 8: reach got targetPose = {x: 9, y: 9, z: 9}, but 'cup' held {x: 1.2, y: 0.4, z: 0.8}"),
				RunLogChecker.check(grasp, run, 1));
	}
}
