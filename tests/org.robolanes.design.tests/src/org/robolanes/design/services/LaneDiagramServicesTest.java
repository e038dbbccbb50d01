package org.robolanes.design.services;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.validation.Issue;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.NamedElement;
import org.robolanes.ResourceComponent;
import org.robolanes.RobolanesFactory;
import org.robolanes.Sequence;
import org.robolanes.analysis.IssueCodes;
import org.robolanes.design.Examples;

/** The Lane Diagram's services on the shipped examples, checked against the validator and the text syntax. */
class LaneDiagramServicesTest {

	/** The diagnostics whose actions the diagram draws in red; their issue data are the actions' names. */
	private static final Set<String> CONFLICT_CODES = Set.of(IssueCodes.CYCLE, IssueCodes.FORBIDDEN_OVERLAP, IssueCodes.DATA_RACE);

	private final LaneDiagramServices services = new LaneDiagramServices();

	static List<Path> everyShippedSequence() {
		return Examples.sequences();
	}

	@ParameterizedTest
	@MethodSource("everyShippedSequence")
	void theActionsDrawnInRedAreExactlyThoseTheValidatorNamesInCycleOverlapAndRaceErrors(Path file) {
		Resource resource = Examples.load(file);
		assertEquals(actionsNamedIn(Examples.validate(resource)), redActions(resource), file.toString());
	}

	/** Without this the comparison above could pass on examples that have no conflict at all. */
	@Test
	void theShippedExamplesHaveEveryKindOfConflict() {
		Set<String> codes = Examples.sequences().stream().map(Examples::load).flatMap(resource -> Examples.validate(resource).stream())
				.map(Issue::getCode).filter(CONFLICT_CODES::contains).collect(Collectors.toSet());
		assertEquals(CONFLICT_CODES, codes);
	}

	private static Set<String> actionsNamedIn(List<Issue> issues) {
		return issues.stream().filter(issue -> CONFLICT_CODES.contains(issue.getCode())).flatMap(issue -> Arrays.stream(issue.getData()))
				.collect(Collectors.toCollection(TreeSet::new));
	}

	private Set<String> redActions(Resource resource) {
		Stream<Action> actions = resource.getContents().isEmpty() || !(resource.getContents().get(0) instanceof Sequence sequence)
				? Stream.empty()
				: sequence.getActions().stream();
		return actions.filter(services::isInConflict).map(Action::getName).collect(Collectors.toCollection(TreeSet::new));
	}

	@Test
	void labelsReadLikeTheSequenceLanguage() {
		Sequence grasp = sequence("service-robot/grasp.lanes");
		assertEquals("MoveTo(target = cup) -> arrived", services.callLabel(grasp.getActions().get(0)));
		assertEquals("MoveManipulator(targetPose = cup, orientation = down) -> status", services.callLabel(grasp.getActions().get(2)));
		assertEquals("CloseGripper()", services.callLabel(grasp.getActions().get(3)));
		assertEquals("cup: Vector3 = {x: 1.2, y: 0.4, z: 0.8}", services.variableLabel(grasp.getVariables().get(0)));
		assertEquals("down: Vector3 = {x: 0.0, y: 0.0, z: -1.0}", services.variableLabel(grasp.getVariables().get(1)));
		assertEquals("arrived: bool", services.variableLabel(grasp.getVariables().get(2)));
	}

	@Test
	void labelsOfABrokenFileShowWhatDoesNotResolveAsAQuestionMark() {
		Sequence broken = sequence("broken/unknown-reference.lanes");
		List<String> labels = broken.getActions().stream().map(services::callLabel).toList();
		assertTrue(labels.stream().anyMatch(label -> label.contains("?")), labels.toString());
	}

	/**
	 * The palette tool's steps (a new Action in the sequence, its definition set, then completeNewAction),
	 * for every definition of every shipped robot class: the sequence still saves as text, and that text
	 * parses back with each new action bound, typed and uniquely named.
	 */
	@ParameterizedTest
	@MethodSource("everyShippedSequence")
	void actionsCreatedOnTheDiagramSaveAsValidText(Path file) throws IOException {
		if (file.toString().contains("/broken/")) {
			return;
		}
		Sequence sequence = sequence(file);
		List<String> created = new ArrayList<>();
		for (ResourceComponent lane : sequence.getRobotClass().getResources()) {
			for (ActionDefinition definition : lane.getActions()) {
				Action action = RobolanesFactory.eINSTANCE.createAction();
				sequence.getActions().add(action);
				action.setDefinition(definition);
				services.completeNewAction(action);
				assertEquals(definition.getParameters().size(), action.getArguments().size(), definition.getName());
				created.add(action.getName());
			}
		}
		assertEquals(created.size(), Set.copyOf(created).size(), "fresh names: " + created);

		Resource reparsed = reparse(sequence.eResource(), file);
		List<Issue> issues = Examples.validate(reparsed);
		Set<String> mustNotOccur = Set.of(IssueCodes.SYNTAX_ERROR, IssueCodes.UNKNOWN_REFERENCE, IssueCodes.UNBOUND_PARAMETER,
				IssueCodes.TYPE_MISMATCH, IssueCodes.DUPLICATE_NAME);
		List<Issue> wrong = issues.stream().filter(issue -> mustNotOccur.contains(issue.getCode())).toList();
		assertEquals(List.of(), wrong, file.toString());
		List<String> reparsedNames = ((Sequence) reparsed.getContents().get(0)).getActions().stream().map(NamedElement::getName).toList();
		assertTrue(reparsedNames.containsAll(created), reparsedNames.toString());
	}

	@Test
	void aNewActionIsNamedAfterItsDefinitionAvoidingNamesInUse() {
		Sequence grasp = sequence("service-robot/grasp.lanes");
		ActionDefinition openGripper = grasp.getActions().get(1).getDefinition();
		grasp.getVariables().get(0).setName("openGripper1");
		Action first = newAction(grasp, openGripper);
		Action second = newAction(grasp, openGripper);
		assertEquals(List.of("openGripper2", "openGripper3"), List.of(first.getName(), second.getName()));
	}

	/** A parameter is bound to a variable of its type where the sequence has one, as the studio does. */
	@Test
	void aNewActionTakesAVariableOfTheParametersType() {
		Sequence grasp = sequence("service-robot/grasp.lanes");
		Action moveTo = newAction(grasp, grasp.getActions().get(0).getDefinition());
		assertEquals("MoveTo(target = cup)", services.callLabel(moveTo));
	}

	@Test
	void theDirectEditAcceptsOnlyAFreeIdentifier() {
		Sequence grasp = sequence("service-robot/grasp.lanes");
		Action first = grasp.getActions().get(0);
		assertTrue(services.isFreeName(first, "driveToCup"));
		assertFalse(services.isFreeName(first, grasp.getActions().get(1).getName()), "the name of another action");
		assertFalse(services.isFreeName(first, "cup"), "the name of a variable");
		assertFalse(services.isFreeName(first, "repeat"), "a keyword");
		assertFalse(services.isFreeName(first, "drive to cup"), "not an identifier");
	}

	@Test
	void deletingAnActionRemovesEveryAfterThatNamesIt() throws IOException {
		Path file = Examples.folder().resolve("service-robot/grasp.lanes");
		Sequence grasp = sequence(file);
		Action reach = grasp.getActions().get(2);
		Action closeGripper = grasp.getActions().get(3);
		assertEquals(List.of(reach), closeGripper.getAfter());

		assertEquals(grasp, services.removeAction(reach));
		assertFalse(grasp.getActions().contains(reach));
		assertEquals(List.of(), closeGripper.getAfter());
		List<Issue> issues = Examples.validate(reparse(grasp.eResource(), file));
		assertTrue(issues.stream().noneMatch(issue -> IssueCodes.SYNTAX_ERROR.equals(issue.getCode())
				|| IssueCodes.UNKNOWN_REFERENCE.equals(issue.getCode())), issues.toString());
	}

	private Action newAction(Sequence sequence, ActionDefinition definition) {
		Action action = RobolanesFactory.eINSTANCE.createAction();
		sequence.getActions().add(action);
		action.setDefinition(definition);
		return services.completeNewAction(action);
	}

	private static Sequence sequence(String path) {
		return sequence(Examples.folder().resolve(path));
	}

	private static Sequence sequence(Path file) {
		return (Sequence) Examples.load(file).getContents().get(0);
	}

	/** Saves the resource as text and parses that text again, as a file beside the original (not written to disk). */
	private static Resource reparse(Resource resource, Path original) throws IOException {
		ByteArrayOutputStream text = new ByteArrayOutputStream();
		resource.save(text, Map.of());
		Path beside = original.resolveSibling("saved-from-diagram.lanes");
		Resource reparsed = Examples.newResourceSet().createResource(URI.createFileURI(beside.toAbsolutePath().toString()));
		reparsed.load(new ByteArrayInputStream(text.toByteArray()), Map.of());
		return reparsed;
	}
}
