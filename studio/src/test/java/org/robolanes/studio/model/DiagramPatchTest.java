package org.robolanes.studio.model;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;

import org.eclipse.glsp.graph.GGraph;
import org.eclipse.glsp.graph.GModelElement;
import org.eclipse.glsp.graph.GNode;
import org.eclipse.glsp.graph.builder.impl.GEdgeBuilder;
import org.eclipse.glsp.graph.builder.impl.GGraphBuilder;
import org.eclipse.glsp.graph.builder.impl.GLabelBuilder;
import org.eclipse.glsp.graph.builder.impl.GNodeBuilder;
import org.junit.jupiter.api.Test;

/** A patch says exactly what changed between two diagrams, element by element. */
class DiagramPatchTest {

	/** Two lanes; lane "a" holds actions at the given x positions, named x0, x1, ...; an edge from x0 to x1. */
	private static GGraph diagram(String laneCss, double... actionsAt) {
		GNodeBuilder a = new GNodeBuilder("node:lane").id("lane_a").position(0, 0).size(500, 60).addCssClass(laneCss);
		for (int i = 0; i < actionsAt.length; i++) {
			a.add(new GNodeBuilder("node:action").id("x" + i).position(actionsAt[i], 5).size(80, 40)
					.add(new GLabelBuilder("label:action-name").id("x" + i + "_name").text("x" + i).build()).build());
		}
		GNode b = new GNodeBuilder("node:lane").id("lane_b").position(0, 60).size(500, 60).build();
		GGraphBuilder graph = new GGraphBuilder().id("lanes").add(a.build()).add(b);
		if (actionsAt.length > 1) {
			graph.add(new GEdgeBuilder("edge:dependency").id("x0_x1").sourceId("x0").targetId("x1").build());
		}
		return graph.build();
	}

	private static List<String> ids(List<? extends GModelElement> elements) {
		return elements.stream().map(GModelElement::getId).toList();
	}

	@Test
	void theSameDiagramNeedsNothing() {
		DiagramPatch patch = DiagramPatch.between(diagram("lane", 10, 100), diagram("lane", 10, 100));
		assertEquals(0, patch.elements());
		assertEquals(8, patch.diagram());
	}

	@Test
	void aRemovedActionGoesWithEverythingInsideIt() {
		DiagramPatch patch = DiagramPatch.between(diagram("lane", 10, 100, 200), diagram("lane", 10, 100));
		assertEquals(List.of("x2"), patch.removed());
		assertEquals(List.of(), patch.changed());
		assertEquals(List.of(), patch.added());
	}

	@Test
	void aMovedActionChangesAloneWithoutItsChildren() {
		DiagramPatch patch = DiagramPatch.between(diagram("lane", 10, 100), diagram("lane", 10, 150));
		assertEquals(List.of("x1"), ids(patch.changed()));
		assertEquals(150, ((GNode) patch.changed().get(0)).getPosition().getX());
		assertEquals(List.of(), patch.changed().get(0).getChildren());
	}

	@Test
	void aChangedLaneKeepsItsActions() {
		DiagramPatch patch = DiagramPatch.between(diagram("lane", 10, 100), diagram("lane busy", 10, 100));
		assertEquals(List.of("lane_a"), ids(patch.changed()));
		assertEquals(List.of(), patch.removed());
	}

	@Test
	void aNewActionComesWithItsPlaceAndLabel() {
		DiagramPatch patch = DiagramPatch.between(diagram("lane", 10), diagram("lane", 10, 100));
		assertEquals(List.of("lane_a:1:x1", "lanes:2:x0_x1"),
				patch.added().stream().map(a -> a.parentId() + ":" + a.index() + ":" + a.element().getId()).toList());
		assertEquals(3, patch.elements());
		assertEquals(8, patch.diagram());
	}
}
