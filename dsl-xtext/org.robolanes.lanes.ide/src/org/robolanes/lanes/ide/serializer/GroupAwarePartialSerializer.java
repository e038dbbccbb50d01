package org.robolanes.lanes.ide.serializer;

import java.util.List;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.change.FeatureChange;
import org.eclipse.xtext.formatting2.regionaccess.IEObjectRegion;
import org.eclipse.xtext.ide.serializer.impl.PartialSerializer;
import org.eclipse.xtext.serializer.analysis.IGrammarConstraintProvider.IConstraint;

/**
 * Xtext 2.42's partial serializer removes a cleared value's own tokens but not the keywords of the
 * optional group around it: clearing a result binding left {@code ->} behind, removing an action's
 * last dependency left {@code after}. When a change leaves a feature without any value, the object
 * that holds it is written anew instead, which drops the whole group.
 */
public class GroupAwarePartialSerializer extends PartialSerializer {

	@Override
	protected List<SerializationStrategy> trySerializeSingleValue(EObject owner, FeatureChange change, IEObjectRegion ownerRegion,
			IConstraint constraint) {
		return owner.eIsSet(change.getFeature()) ? super.trySerializeSingleValue(owner, change, ownerRegion, constraint) : null;
	}

	@Override
	protected List<SerializationStrategy> trySerializeMultiValue(EObject owner, FeatureChange change, IEObjectRegion ownerRegion,
			IConstraint constraint) {
		return owner.eIsSet(change.getFeature()) ? super.trySerializeMultiValue(owner, change, ownerRegion, constraint) : null;
	}
}
