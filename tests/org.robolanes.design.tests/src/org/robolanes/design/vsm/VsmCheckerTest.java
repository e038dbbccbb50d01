package org.robolanes.design.vsm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The checker on deliberately broken copies of the shipped specification: each break is reported. */
class VsmCheckerTest {

	/** The shipped text with one unique piece replaced; fails if the piece is not there exactly once. */
	private static String broken(String original, String replacement) throws IOException {
		String text = Specification.text();
		int at = text.indexOf(original);
		assertTrue(at >= 0 && text.indexOf(original, at + 1) < 0, () -> "not exactly once in the specification: " + original);
		return text.substring(0, at) + replacement + text.substring(at + original.length());
	}

	private static void assertReported(String original, String replacement, String expectedProblem) throws IOException {
		List<String> problems = Specification.check(broken(original, replacement)).problems();
		assertEquals(1, problems.size(), () -> "problems: " + problems);
		assertTrue(problems.get(0).contains(expectedProblem), () -> "problems: " + problems);
	}

	@ParameterizedTest(name = "{0} -> {1}")
	@CsvSource(delimiter = '|', textBlock = """
			domainClass="robolanes::ResourceComponent"       | domainClass="robolanes::Lane"       | domainClass "robolanes::Lane": names no class of robolanes
			domainClass="robolanes::Variable"                | domainClass="Variable"              | domainClass "Variable": names no class of robolanes (write robolanes::Class)
			typeName="robolanes::Action"                     | typeName="robolanes::Acton"         | typeName "robolanes::Acton": names no class of robolanes
			featureName="definition"                         | featureName="lane"                  | featureName "lane": is not a changeable feature of Action
			featureName="after" valueExpression="var:source" | featureName="afterwards" valueExpression="var:source" | featureName "afterwards": is a changeable feature of no class of robolanes
			referenceName="actions"                          | referenceName="variables"           | referenceName "variables": is a containment reference that holds Action of no class of robolanes
			aql:self.robotClass.resources                    | aql:self.robotClass.lanes           | navigates 'lanes', a feature of no class of robolanes
			aql:diagram.target.actions                       | aql:self.target.actions             | navigates 'target', a feature of no class of robolanes
			aql:self.variableLabel()                         | aql:self.variableLabel(self)        | calls 'variableLabel' with 1 argument(s) after the receiver, but the Java extension's takes 0
			aql:self.isInConflict()                          | aql:self.hasConflicts()             | calls 'hasConflicts', which no Java extension and no AQL service offers
			childrenPresentation="VerticalStack"             | childrenLayout="VerticalStack"      | childrenLayout "VerticalStack": ContainerMapping has no feature 'childrenLayout'
			childrenPresentation="VerticalStack"             | childrenPresentation="Vertical"     | childrenPresentation "Vertical": is not one of FreeForm, List, HorizontalStack, VerticalStack
			labelPosition="node">                            | labelPosition="inside">             | labelPosition "inside": is not one of border, node
			xsi:type="tool_1:Unset"                          | xsi:type="tool_1:Remove"            | xsi:type "tool_1:Remove": is not a class of Sirius's specification meta-model that sirius-metamodel.txt knows
			@entries[name='red']                             | @entries[name='crimson']            | color, href "environment:/viewpoint#//@systemColors/@entries[name='crimson']": names no system colour of Sirius
			<sourceVariable name="source"/>                  | ''                                  | ownedTools 'CreateDependency', sourceVariable "": is required on EdgeCreationDescription
			""")
	void aBrokenNameIsReported(String original, String replacement, String expectedProblem) throws IOException {
		assertReported(original, replacement, expectedProblem);
	}

	@Test
	void aMappingReferenceToAMissingMappingIsReported() throws IOException {
		String text = Specification.text().replace("@subNodeMappings[name='Action']\" targetFinderExpression",
				"@subNodeMappings[name='Actions']\" targetFinderExpression");
		List<String> problems = Specification.check(text).problems();
		assertEquals(1, problems.size(), () -> "problems: " + problems);
		assertTrue(problems.get(0).startsWith("edgeMappings 'Dependency', targetMapping \"//@ownedViewpoints"), problems.get(0));
		assertTrue(problems.get(0).endsWith("refers to nothing in this file: the fragment names nothing at '@subNodeMappings[name='Actions']'"),
				problems.get(0));
	}

	@Test
	void aReferenceToTheWrongKindOfElementIsReported() throws IOException {
		assertReported("@ownedTools[name='RenameAction']", "@ownedTools[name='DeleteAction']",
				"labelDirectEdit \"//@ownedViewpoints[name='RoboLanes']/@ownedRepresentations[name='Lane%20Diagram']/@defaultLayer/@toolSections.0"
						+ "/@ownedTools[name='DeleteAction']\": refers to ownedTools 'DeleteAction', a DeleteElementDescription, where a DirectEditLabel is needed");
	}

	@Test
	void anElementThatIsNoFeatureOfItsClassIsReported() throws IOException {
		List<String> problems = Specification.check(broken("<mask mask=\"{0}\"/>", "<editMask mask=\"{0}\"/>")).problems();
		assertEquals(List.of("editMask, <editMask> \"\": DirectEditLabel has no feature 'editMask'",
				"ownedTools 'RenameAction', mask \"\": is required on DirectEditLabel"), problems);
	}

	/** A container's style where a node's belongs: reported as the wrong class, then its features that a node style lacks. */
	@Test
	void aContainedElementOfTheWrongClassIsReported() throws IOException {
		List<String> problems = Specification.check(broken("<style xsi:type=\"style:SquareDescription\" borderSizeComputationExpression=\"2\"",
				"<style xsi:type=\"style:FlatContainerStyleDescription\" borderSizeComputationExpression=\"2\"")).problems();
		assertEquals("style, xsi:type \"style:FlatContainerStyleDescription\": a FlatContainerStyleDescription is not a NodeStyleDescription,"
				+ " which style holds", problems.get(0));
		assertTrue(problems.contains("style, labelPosition \"node\": FlatContainerStyleDescription has no feature 'labelPosition'"), problems.toString());
	}

	/** Many-valued enumeration attributes are written as elements of their own: their values are checked too. */
	@Test
	void anEnumerationValueWrittenAsAnElementIsReported() throws IOException {
		String text = Specification.text().replaceFirst("<labelFormat>bold</labelFormat>", "<labelFormat>heavy</labelFormat>");
		assertEquals(List.of("labelFormat, labelFormat \"heavy\": is not one of italic, bold, underline, strike_through"),
				Specification.check(text).problems());
	}

	/** The variables' list moved into the stack of lanes: Sirius could not draw it there. */
	@Test
	void aNodeDirectlyInsideARegionContainerIsReported() throws IOException {
		String text = Specification.text();
		String variables = text.substring(text.indexOf("<subNodeMappings name=\"Variable\""), text.indexOf("</subNodeMappings>",
				text.indexOf("<subNodeMappings name=\"Variable\"")) + "</subNodeMappings>".length());
		String moved = broken("</subContainerMappings>", "</subContainerMappings>" + variables.replace("name=\"Variable\"", "name=\"LaneVariable\""));
		assertEquals(List.of("containerMappings 'Sequence', childrenPresentation \"VerticalStack\": a region container holds regions"
				+ " (sub-containers) only, not subNodeMappings 'LaneVariable'"), Specification.check(moved).problems());
	}

	@Test
	void anIndexPastTheEndIsReported() throws IOException {
		assertReported("@toolSections.0/@ownedTools[name='DeleteDependency']", "@toolSections.1/@ownedTools[name='DeleteDependency']",
				"the fragment names nothing at '@toolSections.1'");
	}

	@Test
	void aMissingRequiredReferenceIsReported() throws IOException {
		String edge = "edgeMappings=\"//@ownedViewpoints[name='RoboLanes']/@ownedRepresentations[name='Lane%20Diagram']/@defaultLayer/@edgeMappings[name='Dependency']\"";
		assertReported(edge, "", "ownedTools 'CreateDependency', edgeMappings \"\": is required on EdgeCreationDescription");
	}

	@Test
	void aTypeLiteralOfAnotherPackageOrClassIsReported() throws IOException {
		assertReported("aql:self.variables", "aql:self.variables->filter(robolanes::Var)", "'robolanes::Var' names no type of robolanes");
	}

	@Test
	void aServicesClassThatDoesNotExistIsReportedAndThenEveryServiceCall() throws IOException {
		List<String> problems = Specification.check(broken("org.robolanes.design.services.LaneDiagramServices",
				"org.robolanes.design.services.LaneServices")).problems();
		assertTrue(problems.get(0).contains("qualifiedClassName \"org.robolanes.design.services.LaneServices\": no class of that name"),
				problems.get(0));
		assertTrue(problems.stream().anyMatch(p -> p.contains("calls 'callLabel', which no Java extension")), problems.toString());
	}

	@Test
	void theWrongMetaModelIsReported() throws IOException {
		assertReported("http://www.robolanes.org/robolanes/1.0#/", "http://www.robolanes.org/robolanes/2.0#/",
				"the meta-model is http://www.robolanes.org/robolanes/1.0#/");
	}

	@Test
	void siriusNavigationsAreAllowedOnlyFromSiriusVariables() throws IOException {
		assertEquals(List.of(), Specification.check(broken("aql:elementView.targetNode.target", "aql:elementView.sourceNode.target")).problems());
		assertReported("aql:elementView.targetNode.target", "aql:element.targetNode.target", "navigates 'targetNode'");
	}

	@Test
	void stringLiteralsAreNotReadAsNavigations() throws IOException {
		assertEquals(List.of(), Specification.check(broken("aql:self.name + ' lanes'", "aql:self.name + ' self.lanes and x.y() '")).problems());
	}

	@Test
	void aDoctypeOrExternalEntityIsRefused() {
		String withEntity = """
				<?xml version="1.0"?>
				<!DOCTYPE Group [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
				<Group name="&secret;"/>
				""";
		IOException refused = assertThrows(IOException.class, () -> Specification.parse(withEntity));
		assertTrue(refused.getMessage().contains("DOCTYPE"), refused.getMessage());
	}
}
