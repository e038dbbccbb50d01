package org.robolanes.robotclass.scoping;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.EReference;
import org.eclipse.xtext.EcoreUtil2;
import org.eclipse.xtext.scoping.IScope;
import org.robolanes.RobolanesPackage;
import org.robolanes.RobotClass;

/**
 * Names in a robot class: types are its own structs and the primitive types; "not simultaneous
 * with" names its own resources and actions. Nothing reaches into other robot classes.
 */
public class RobotClassScopeProvider extends AbstractRobotClassScopeProvider {

	@Override
	public IScope getScope(EObject context, EReference reference) {
		RobotClass robotClass = EcoreUtil2.getContainerOfType(context, RobotClass.class);
		if (reference.getEReferenceType() == RobolanesPackage.Literals.DATA_TYPE) {
			return TypeScopes.dataTypes(robotClass, TypeScopes.resourceSetOf(context));
		}
		if (reference == RobolanesPackage.Literals.ACTION_DEFINITION__NOT_SIMULTANEOUS_WITH) {
			return TypeScopes.exclusionTargets(robotClass);
		}
		return super.getScope(context, reference);
	}
}
