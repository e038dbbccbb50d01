package org.robolanes.studio.model;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.function.Consumer;


import org.eclipse.emf.ecore.EClass;
import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.InternalEObject;
import org.eclipse.emf.ecore.EReference;
import org.eclipse.emf.ecore.EStructuralFeature;
import org.eclipse.emf.ecore.util.EcoreUtil;
import org.eclipse.emf.ecore.util.EcoreUtil.EqualityHelper;
import org.eclipse.glsp.graph.GDimension;
import org.eclipse.glsp.graph.GModelElement;
import org.eclipse.glsp.graph.GModelRoot;
import org.eclipse.glsp.graph.GPoint;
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
 * @param diagram  how many elements the new diagram has
 */
public record DiagramPatch(List<String> removed, List<GModelElement> changed, List<Addition> added, int elements, int diagram) {

	/** A new element, to be the {@code index}th child of the element {@code parentId}. */
	public record Addition(String parentId, int index, GModelElement element) {
	}

	public static DiagramPatch between(GModelRoot shown, GModelRoot next) {
		Builder builder = new Builder();
		forEachInside(shown, element -> builder.old.put(element.getId(), new Shown(element, builder.old.size())));
		builder.compareChildren(shown, next);
		builder.collectRemoved(shown);
		return new DiagramPatch(builder.removed, builder.changed, builder.added, builder.removed.size() + builder.changed.size() + builder.addedElements,
				1 + builder.compared + builder.addedElements);
	}

	/** Whether sending the patch beats sending the diagram: it is less than half the size. */
	public boolean isWorthSending() {
		return elements * 2 < diagram;
	}

	/** An element of the shown diagram, and its place in document order. */
	private record Shown(GModelElement element, int place) {
	}

	private static final class Builder {
		private final Map<String, Shown> old = new HashMap<>();
		private final Set<GModelElement> matched = Collections.newSetFromMap(new IdentityHashMap<>());
		private final Map<EClass, int[]> properties = new HashMap<>();
		private final EqualityHelper equality = new EqualityHelper();
		private final List<String> removed = new ArrayList<>();
		private final List<GModelElement> changed = new ArrayList<>();
		private final List<Addition> added = new ArrayList<>();
		private int addedElements;
		private int compared;

		/** Children that stay in the same parent and order are compared; any others count as new. */
		void compareChildren(GModelElement shown, GModelElement next) {
			matched.add(shown);
			List<GModelElement> children = next.getChildren();
			int lastPlace = -1;
			for (int i = 0; i < children.size(); i++) {
				GModelElement child = children.get(i);
				Shown previous = old.get(child.getId());
				if (previous != null && previous.element().getParent() == shown && previous.place() > lastPlace
						&& previous.element().eClass() == child.eClass() && Objects.equals(previous.element().getType(), child.getType())) {
					lastPlace = previous.place();
					compared++;
					if (!sameOwnProperties(previous.element(), child)) {
						changed.add(withoutChildren(child));
					}
					compareChildren(previous.element(), child);
				} else {
					added.add(new Addition(next.getId(), i, child));
					addedElements += size(child);
				}
			}
		}

		/** The shown elements no longer there, outermost only. */
		void collectRemoved(GModelElement shown) {
			for (GModelElement child : shown.getChildren()) {
				if (matched.contains(child)) {
					collectRemoved(child);
				} else {
					removed.add(child.getId());
				}
			}
		}

		private boolean sameOwnProperties(GModelElement a, GModelElement b) {
			InternalEObject x = (InternalEObject) a;
			InternalEObject y = (InternalEObject) b;
			try {
				for (int id : properties.computeIfAbsent(a.eClass(), DiagramPatch::ownProperties)) {
					if (!sameValue(x.eGet(id, false, true), y.eGet(id, false, true))) {
						return false;
					}
				}
				return true;
			} finally {
				equality.clear();
			}
		}

		/** Points, sizes and map entries, which most elements have, compared directly; other values as EMF compares them. */
		private boolean sameValue(Object u, Object v) {
			if (u instanceof GPoint p && v instanceof GPoint q) {
				return p.getX() == q.getX() && p.getY() == q.getY();
			}
			if (u instanceof GDimension p && v instanceof GDimension q) {
				return p.getWidth() == q.getWidth() && p.getHeight() == q.getHeight();
			}
			if (u instanceof List<?> us && v instanceof List<?> vs) {
				if (us.size() != vs.size()) {
					return false;
				}
				for (int i = 0; i < us.size(); i++) {
					if (!sameValue(us.get(i), vs.get(i))) {
						return false;
					}
				}
				return true;
			}
			if (u instanceof Map.Entry<?, ?> p && v instanceof Map.Entry<?, ?> q) {
				// An argument or a layout option (EMF's map entries, objects of their own).
				return Objects.equals(p.getKey(), q.getKey()) && sameValue(p.getValue(), q.getValue());
			}
			return u instanceof EObject single && v instanceof EObject other ? equality.equals(single, other) : Objects.equals(u, v);
		}
	}

	/** How many elements there are in a part of a diagram, itself included. */
	private static int size(GModelElement element) {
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

	/** The feature ids of an element type's own properties. */
	private static int[] ownProperties(EClass type) {
		return type.getEAllStructuralFeatures().stream().filter(DiagramPatch::isOwnProperty).mapToInt(type::getFeatureID).toArray();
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
