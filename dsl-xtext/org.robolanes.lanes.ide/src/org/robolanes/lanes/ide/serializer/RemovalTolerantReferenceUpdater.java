package org.robolanes.lanes.ide.serializer;

import java.util.List;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.EReference;
import org.eclipse.xtext.formatting2.regionaccess.ISemanticRegion;
import org.eclipse.xtext.ide.serializer.hooks.IUpdatableReference;
import org.eclipse.xtext.ide.serializer.impl.ReferenceUpdater;

/**
 * Xtext 2.42's reference updater reads each reference of the old text from the new model, and fails
 * when the edit removed it: a deleted action leaves the {@code after} lists that named it shorter
 * (it reads past their end, eclipse-xtext#2511), and a cleared result binding leaves the reference
 * unset (it throws). A reference that the edit removed has nothing left to update.
 */
public class RemovalTolerantReferenceUpdater extends ReferenceUpdater {

	@Override
	protected IUpdatableReference createUpdatableReference(ISemanticRegion current) {
		if (current.getContainingFeature() instanceof EReference reference) {
			Object value = current.getContainingRegion().getSemanticElement().eGet(reference);
			boolean removed = reference.isMany() ? current.getIndexInContainingFeature() >= ((List<?>) value).size() : !(value instanceof EObject);
			if (removed) {
				return null;
			}
		}
		return super.createUpdatableReference(current);
	}
}
