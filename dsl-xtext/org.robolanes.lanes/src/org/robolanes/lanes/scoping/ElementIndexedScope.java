package org.robolanes.lanes.scoping;

import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.naming.QualifiedName;
import org.eclipse.xtext.resource.IEObjectDescription;
import org.eclipse.xtext.scoping.IScope;
import org.eclipse.xtext.scoping.Scopes;
import org.eclipse.xtext.scoping.impl.MapBasedScope;

/**
 * The elements of one list of a sequence (its variables, its actions), found by name and also by
 * element in constant time. The serializer asks by element for the name of every reference it
 * writes; the scopes Xtext makes answer that by going through all of their elements, which made
 * writing one action of a long sequence take milliseconds.
 */
final class ElementIndexedScope extends MapBasedScope {

	private final Map<EObject, IEObjectDescription> byElement = new IdentityHashMap<>();

	private ElementIndexedScope(Map<QualifiedName, IEObjectDescription> byName) {
		super(IScope.NULLSCOPE, byName, false);
		byName.values().forEach(description -> byElement.put(description.getEObjectOrProxy(), description));
	}

	/** The named ones of {@code elements}; of several with one name, the last (as {@link MapBasedScope} has it). */
	static IScope of(List<? extends EObject> elements) {
		Map<QualifiedName, IEObjectDescription> byName = new LinkedHashMap<>();
		Scopes.scopedElementsFor(elements).forEach(description -> byName.put(description.getName(), description));
		return new ElementIndexedScope(byName);
	}

	@Override
	public Iterable<IEObjectDescription> getElements(EObject object) {
		IEObjectDescription found = byElement.get(object);
		return found != null ? List.of(found) : super.getElements(object);
	}
}
