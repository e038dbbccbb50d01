package org.robolanes.lanes.tests;

import static org.robolanes.lanes.tests.Diagnostics.assertClean;
import static org.robolanes.lanes.tests.Diagnostics.assertDiagnostic;
import static org.robolanes.lanes.tests.Diagnostics.assertNoDiagnostic;

import java.nio.file.Path;
import java.util.List;

import org.eclipse.xtext.diagnostics.Severity;
import org.eclipse.xtext.testing.InjectWith;
import org.eclipse.xtext.testing.extensions.InjectionExtension;
import org.eclipse.xtext.validation.Issue;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.robolanes.analysis.IssueCodes;

import com.google.inject.Inject;
import com.google.inject.Injector;

/** The rules of robot-class files, each broken and kept. */
@ExtendWith(InjectionExtension.class)
@InjectWith(LanesInjectorProvider.class)
class RobotClassValidationTest {

	@Inject
	private Injector injector;

	@TempDir
	Path folder;

	private List<Issue> validate(String text) {
		return new TestWorkspace(folder, injector).file("robot.robotclass", text).validate("robot.robotclass");
	}

	@Test
	void aByteOrderMarkBeforeTheRobotClassIsWhitespace() {
		assertClean(validate("\uFEFFrobot class R\nresource Arm { action Open() }\n"));
	}

	@Test
	void twoResourcesOfOneNameAreADuplicate() {
		List<Issue> issues = validate("""
				robot class R
				resource Arm { action Open() }
				resource Arm { action Close() }
				""");
		assertDiagnostic(issues, IssueCodes.DUPLICATE_NAME, Severity.ERROR, 3, "Duplicate name 'Arm'", "a resource 'Arm' in robot class R");
	}

	@Test
	void aStructAndAResourceShareOneNamespace() {
		List<Issue> issues = validate("""
				robot class R
				struct Arm { x: int }
				resource Arm { action Open() }
				""");
		assertDiagnostic(issues, IssueCodes.DUPLICATE_NAME, Severity.ERROR, 3, "there is already a struct 'Arm'");
	}

	@Test
	void fieldsActionsAndParametersAreUniqueWithinTheirOwner() {
		List<Issue> issues = validate("""
				robot class R
				struct P {
				    x: int
				    x: float
				}
				resource Arm {
				    action Move(to: P, to: P)
				    action Move()
				}
				""");
		assertDiagnostic(issues, IssueCodes.DUPLICATE_NAME, Severity.ERROR, 4, "a field 'x' in struct P");
		assertDiagnostic(issues, IssueCodes.DUPLICATE_NAME, Severity.ERROR, 7, "a parameter 'to' in action Move");
		assertDiagnostic(issues, IssueCodes.DUPLICATE_NAME, Severity.ERROR, 8, "an action 'Move' in resource Arm");
	}

	@Test
	void sameActionNameOnDifferentResourcesIsFine() {
		assertClean(validate("""
				robot class R
				resource LeftArm { action Open() }
				resource RightArm { action Open() }
				"""));
	}

	@Test
	void aStructMayNotTakeTheNameOfAPrimitiveType() {
		assertDiagnostic(validate("robot class R\nstruct float { x: int }\n"), IssueCodes.DUPLICATE_NAME, Severity.ERROR, 2,
				"it is a built-in type");
	}

	@Test
	void aStructThatContainsItselfThroughAnotherIsRecursive() {
		List<Issue> issues = validate("""
				robot class R
				struct Node {
				    value: int
				    next: Link
				}
				struct Link { target: Node }
				""");
		assertDiagnostic(issues, IssueCodes.RECURSIVE_STRUCT, Severity.ERROR, 2, "Node.next -> Link.target -> Node");
		assertDiagnostic(issues, IssueCodes.RECURSIVE_STRUCT, Severity.ERROR, 6, "Link.target -> Node.next -> Link");
	}

	@Test
	void aStructThatContainsItselfDirectlyIsRecursive() {
		assertDiagnostic(validate("robot class R\nstruct Node { next: Node }\n"), IssueCodes.RECURSIVE_STRUCT, Severity.ERROR, 2,
				"Node.next -> Node");
	}

	@Test
	void nestedStructsWithoutACycleAreFine() {
		List<Issue> issues = validate("""
				robot class R
				struct Vector3 { x: float y: float z: float }
				struct Pose { position: Vector3 orientation: Vector3 }
				struct Grasp { pose: Pose width: float }
				""");
		assertNoDiagnostic(issues, IssueCodes.RECURSIVE_STRUCT);
		assertClean(issues);
	}

	@Test
	void unknownTypesAndExclusionTargetsAreUnknownReferencesWithASuggestion() {
		List<Issue> issues = validate("""
				robot class R
				struct Vector3 { x: float }
				resource Base {
				    action MoveTo(target: Vectr3)
				        not simultaneous with Arm.Opn
				}
				resource Arm { action Open() }
				""");
		assertDiagnostic(issues, IssueCodes.UNKNOWN_REFERENCE, Severity.ERROR, 4, "Unknown type 'Vectr3'", "Did you mean 'Vector3'?");
		assertDiagnostic(issues, IssueCodes.UNKNOWN_REFERENCE, Severity.ERROR, 5, "Unknown resource or action 'Arm.Opn'",
				"Did you mean 'Arm.Open'?");
	}

	@Test
	void anExclusionMayNameOnlyTheSameRobotClass() {
		new TestWorkspace(folder, injector).file("other.robotclass", "robot class Other\nresource Camera { action Snap() }\n");
		List<Issue> issues = validate("""
				robot class R
				resource Arm {
				    action Open() not simultaneous with Camera
				}
				""");
		assertDiagnostic(issues, IssueCodes.UNKNOWN_REFERENCE, Severity.ERROR, 3, "Unknown resource or action 'Camera'");
	}

	@Test
	void brokenTextIsASyntaxErrorInWords() {
		assertDiagnostic(validate("robot class R\nresource {\n}\n"), IssueCodes.SYNTAX_ERROR, Severity.ERROR, 2,
				"missing a name");
	}
}
