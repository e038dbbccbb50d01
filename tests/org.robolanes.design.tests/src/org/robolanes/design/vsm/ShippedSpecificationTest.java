package org.robolanes.design.vsm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.robolanes.design.services.LaneDiagramServices;
import org.w3c.dom.Document;
import org.w3c.dom.Element;

/** description/robolanes.odesign: consistent with the meta-model and the services, and shaped as a lane diagram. */
class ShippedSpecificationTest {

	private static final String DIAGRAM = "//@ownedViewpoints[name='RoboLanes']/@ownedRepresentations[name='Lane%20Diagram']";
	private static final String LANES = DIAGRAM + "/@defaultLayer/@containerMappings[name='Sequence']";
	private static final String LANE = LANES + "/@subContainerMappings[name='Lane']";
	private static final String ACTION = LANE + "/@subNodeMappings[name='Action']";
	private static final String TOOLS = DIAGRAM + "/@defaultLayer/@toolSections.0";

	@Test
	void theSpecificationNamesOnlyWhatExists() throws IOException {
		VsmChecker.Result result = Specification.check(Specification.text());
		assertEquals(List.of(), result.problems());
		assertTrue(result.expressions() >= 20 && result.references() >= 10 && result.serviceCalls() >= 6, result.toString());
	}

	@Test
	void theDiagramOfASequenceStacksOneFreeFormLanePerResource() throws IOException {
		Document vsm = Specification.parse(Specification.text());
		Element diagram = element(vsm, DIAGRAM);
		assertEquals("DiagramDescription", VsmXml.type(diagram));
		assertEquals("robolanes::Sequence", diagram.getAttribute("domainClass"));
		Element lanes = element(vsm, LANES);
		assertEquals("VerticalStack", lanes.getAttribute("childrenPresentation"));
		Element lane = element(vsm, LANE);
		assertEquals("robolanes::ResourceComponent", lane.getAttribute("domainClass"));
		assertEquals("aql:self.robotClass.resources", lane.getAttribute("semanticCandidatesExpression"));
		assertEquals("", lane.getAttribute("childrenPresentation"), "FreeForm, the default");
		Element action = element(vsm, ACTION);
		assertEquals("robolanes::Action", action.getAttribute("domainClass"));
		assertEquals("aql:diagram.target.actions->select(action | action.lane = self)", action.getAttribute("semanticCandidatesExpression"));
	}

	@Test
	void actionsInConflictAreRedAndLabelledWithNameAndCall() throws IOException {
		Element action = element(Specification.parse(Specification.text()), ACTION);
		Element conditional = VsmXml.children(action, "conditionnalStyles").get(0);
		assertEquals("aql:self.isInConflict()", conditional.getAttribute("predicateExpression"));
		Element red = VsmXml.children(VsmXml.children(conditional, "style").get(0), "color").get(0);
		assertEquals("environment:/viewpoint#//@systemColors/@entries[name='red']", red.getAttribute("href"));
		for (Element style : List.of(VsmXml.children(action, "style").get(0), VsmXml.children(conditional, "style").get(0))) {
			assertEquals("aql:self.name + ': ' + self.callLabel()", style.getAttribute("labelExpression"));
		}
	}

	@Test
	void dependencyEdgesRunFromEachPredecessorToTheActionThatComesAfterIt() throws IOException {
		Document vsm = Specification.parse(Specification.text());
		Element edge = element(vsm, DIAGRAM + "/@defaultLayer/@edgeMappings[name='Dependency']");
		assertEquals(ACTION, edge.getAttribute("sourceMapping"));
		assertEquals(ACTION, edge.getAttribute("targetMapping"));
		assertEquals("aql:self.eContainer().actions->select(successor | successor.after->includes(self))",
				edge.getAttribute("targetFinderExpression"));
	}

	@Test
	void thePaletteCreatesActionsAndDependenciesAndTheActionsCanBeRenamedAndDeleted() throws IOException {
		Document vsm = Specification.parse(Specification.text());
		Element createAction = element(vsm, TOOLS + "/@ownedTools[name='CreateAction']");
		assertEquals("NodeCreationDescription", VsmXml.type(createAction));
		assertEquals(ACTION, createAction.getAttribute("nodeMappings"));
		Element createDependency = element(vsm, TOOLS + "/@ownedTools[name='CreateDependency']");
		assertEquals("EdgeCreationDescription", VsmXml.type(createDependency));
		Element action = element(vsm, ACTION);
		assertEquals(TOOLS + "/@ownedTools[name='RenameAction']", action.getAttribute("labelDirectEdit"));
		assertEquals(TOOLS + "/@ownedTools[name='DeleteAction']", action.getAttribute("deletionDescription"));
		Element rename = element(vsm, TOOLS + "/@ownedTools[name='RenameAction']");
		Element onlyIfFree = VsmXml.children(VsmXml.children(rename, "initialOperation").get(0), "firstModelOperations").get(0);
		assertEquals("If", VsmXml.type(onlyIfFree));
		assertEquals("aql:self.isFreeName(arg0)", onlyIfFree.getAttribute("conditionExpression"));
		assertEquals("aql:false", element(vsm, TOOLS + "/@ownedTools[name='KeepInText']").getAttribute("precondition"),
				"Sirius disables Delete where a delete tool's precondition is false");
		for (String keptInText : List.of(LANES, LANE, DIAGRAM + "/@defaultLayer/@containerMappings[name='Variables']")) {
			assertEquals(TOOLS + "/@ownedTools[name='KeepInText']", element(vsm, keptInText).getAttribute("deletionDescription"), keptInText);
		}
	}

	@Test
	void theServicesAreTheJavaExtension() throws IOException {
		Document vsm = Specification.parse(Specification.text());
		List<String> extensions = VsmXml.elements(vsm).stream().filter(e -> e.getLocalName().equals("ownedJavaExtensions"))
				.map(e -> e.getAttribute("qualifiedClassName")).toList();
		assertEquals(List.of(LaneDiagramServices.class.getName()), extensions);
	}

	private static Element element(Document vsm, String fragment) {
		VsmXml.Resolution resolution = VsmXml.resolve(vsm, fragment);
		assertTrue(resolution.element() != null, () -> fragment + " " + resolution.failure());
		return resolution.element();
	}
}
