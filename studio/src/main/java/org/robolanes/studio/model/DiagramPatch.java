package org.robolanes.studio.model;

import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.Consumer;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.EReference;
import org.eclipse.emf.ecore.EStructuralFeature;
import org.eclipse.emf.ecore.util.EcoreUtil;
import org.eclipse.glsp.graph.GModelElement;
import org.eclipse.glsp.graph.GModelRoot;
import org.eclipse.glsp.graph.GraphPackage;

/**
 * What changed between the diagram the client shows and a new one, element by element (matched by
 * id): elements gone, elements whose own properties changed (sent without their children, which are
 * compared on their own), and new elements with their parent and place. After an edit of a large
 * sequence this is a few dozen elements where the whole diagram is thousands.
 *
 * @param removed  ids of elements no longer there (not those inside them)
 * @param changed  copies of changed elements, without children
 * @param added    new elements, each with everything inside it
 * @param elements how many elements all of that amounts to
 */
public record DiagramPatch(List<String> removed, List<GModelElement> changed, List<Addition> added, int elements) {

	/** A new element, to be the {@code index}th child of the element {@code parentId}. */
	public record Addition(String parentId, int index, GModelElement element) {
	}

	public static DiagramPatch between(GModelRoot shown, GModelRoot next) {
		Map<String, GModelElement> old = new HashMap<>();
		Map<GModelElement, Integer> places = new HashMap<>();
		forEachInside(shown, element -> {
			old.put(element.getId(), element);
			places.put(element, places.size());
		});
		Builder builder = new Builder(old, places);
		builder.compareChildren(shown, next);
		old.values().stream().filter(element -> !builder.matched.containsKey(element.getId()) && builder.matched.containsKey(element.getParent().getId()))
				.forEach(element -> builder.removed.add(element.getId()));
		return new DiagramPatch(builder.removed, builder.changed, builder.added, builder.removed.size() + builder.changed.size() + builder.addedElements);
	}

	private static final class Builder {
		private final Map<String, GModelElement> old;
		private final Map<GModelElement, Integer> places;
		private final Map<String, GModelElement> matched = new HashMap<>();
		private final List<String> removed = new ArrayList<>();
		private final List<GModelElement> changed = new ArrayList<>();
		private final List<Addition> added = new ArrayList<>();
		private int addedElements;

		Builder(Map<String, GModelElement> old, Map<GModelElement, Integer> places) {
			this.old = old;
			this.places = places;
		}

		/** Children that stay in the same parent and order are compared; any others count as new. */
		void compareChildren(GModelElement shown, GModelElement next) {
			matched.put(next.getId(), next);
			List<GModelElement> children = next.getChildren();
			int lastPlace = -1;
			for (int i = 0; i < children.size(); i++) {
				GModelElement child = children.get(i);
				GModelElement previous = old.get(child.getId());
				// Document order in the old diagram: among the children of one parent, their order.
				int place = previous == null || previous.getParent() != shown ? -1 : places.get(previous);
				if (place > lastPlace && previous.eClass() == child.eClass() && Objects.equals(previous.getType(), child.getType())) {
					lastPlace = place;
					if (!sameOwnProperties(previous, child)) {
						changed.add(withoutChildren(child));
					}
					compareChildren(previous, child);
				} else {
					added.add(new Addition(next.getId(), i, child));
					addedElements += size(child);
				}
			}
		}
	}

	/** How many elements there are in a diagram or part of one, itself included. */
	public static int size(GModelElement element) {
		int[] count = { 1 };
		forEachInside(element, inside -> count[0]++);
		return count[0];
	}

	/** Every element inside {@code element}, in document order (labels, nodes, edges: not their points or sizes). */
	private static void forEachInside(GModelElement element, Consumer<GModelElement> action) {
		for (GModelElement child : element.getChildren()) {
			action.accept(child);
			forEachInside(child, action);
		}
	}

	/** The properties the client draws from: every feature but the children, the parent and the revision. */
	private static boolean isOwnProperty(EStructuralFeature feature) {
		return feature != GraphPackage.Literals.GMODEL_ELEMENT__CHILDREN && feature != GraphPackage.Literals.GMODEL_ELEMENT__PARENT
				&& feature != GraphPackage.Literals.GMODEL_ROOT__REVISION && !feature.isTransient() && !feature.isDerived()
				&& (!(feature instanceof EReference reference) || reference.isContainment());
	}

	@SuppressWarnings("unchecked")
	private static boolean sameOwnProperties(GModelElement a, GModelElement b) {
		for (EStructuralFeature feature : a.eClass().getEAllStructuralFeatures()) {
			if (!isOwnProperty(feature)) {
				continue;
			}
			Object x = a.eGet(feature);
			Object y = b.eGet(feature);
			boolean same = !(feature instanceof EReference) ? Objects.equals(x, y)
					: feature.isMany() ? EcoreUtil.equals((List<EObject>) x, (List<EObject>) y) : EcoreUtil.equals((EObject) x, (EObject) y);
			if (!same) {
				return false;
			}
		}
		return true;
	}

	@SuppressWarnings("unchecked")
	private static GModelElement withoutChildren(GModelElement element) {
		GModelElement copy = (GModelElement) EcoreUtil.create(element.eClass());
		for (EStructuralFeature feature : element.eClass().getEAllStructuralFeatures()) {
			if (isOwnProperty(feature) && element.eIsSet(feature)) {
				Object value = element.eGet(feature);
				copy.eSet(feature, !(feature instanceof EReference) ? value
						: feature.isMany() ? EcoreUtil.copyAll((Collection<EObject>) value) : EcoreUtil.copy((EObject) value));
			}
		}
		return copy;
	}
}
