package org.robolanes.robotclass.validation;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.validation.Check;
import org.eclipse.xtext.validation.ComposedChecks;
import org.robolanes.ActionDefinition;
import org.robolanes.DataType;
import org.robolanes.Field;
import org.robolanes.NamedElement;
import org.robolanes.PrimitiveKind;
import org.robolanes.ResourceComponent;
import org.robolanes.RobolanesPackage;
import org.robolanes.RobotClass;
import org.robolanes.StructType;
import org.robolanes.analysis.IssueCodes;

/** The rules of robot classes; each message says what to change. */
@ComposedChecks(validators = DurationValidator.class)
public class RobotClassValidator extends AbstractRobotClassValidator {

	/** Structs and resources share one namespace (both become names in generated code). */
	@Check
	public void checkTopLevelNamesAreUnique(RobotClass robotClass) {
		List<NamedElement> topLevel = new ArrayList<>(robotClass.getTypes());
		topLevel.addAll(robotClass.getResources());
		reportDuplicates(topLevel, "robot class " + robotClass.getName());
	}

	@Check
	public void checkStructDoesNotShadowPrimitiveType(StructType struct) {
		if (struct.getName() != null && PrimitiveKind.get(struct.getName()) != null) {
			error("Duplicate name '" + struct.getName() + "': it is a built-in type. Rename the struct.", struct,
					RobolanesPackage.Literals.NAMED_ELEMENT__NAME, IssueCodes.DUPLICATE_NAME);
		}
	}

	@Check
	public void checkFieldNamesAreUnique(StructType struct) {
		reportDuplicates(struct.getFields(), "struct " + struct.getName());
	}

	@Check
	public void checkActionNamesAreUnique(ResourceComponent resource) {
		reportDuplicates(resource.getActions(), "resource " + resource.getName());
	}

	@Check
	public void checkParameterNamesAreUnique(ActionDefinition action) {
		reportDuplicates(action.getParameters(), "action " + action.getName());
	}

	@Check
	public void checkStructIsNotRecursive(StructType struct) {
		List<String> path = pathBackTo(struct, struct, new ArrayList<>(), new ArrayList<>());
		if (path != null) {
			error("Struct '" + struct.getName() + "' contains itself: " + String.join(" -> ", path)
					+ ". A struct cannot contain itself, directly or through other structs; remove one of these fields.",
					struct, RobolanesPackage.Literals.NAMED_ELEMENT__NAME, IssueCodes.RECURSIVE_STRUCT);
		}
	}

	/** The fields leading from {@code current} back to {@code start}, as {@code A.b -> B.a -> A}, or {@code null}. */
	private static List<String> pathBackTo(StructType start, StructType current, List<String> path, List<StructType> visited) {
		visited.add(current);
		for (Field field : current.getFields()) {
			DataType type = field.getType();
			if (!(type instanceof StructType next) || next.eIsProxy()) {
				continue;
			}
			path.add(current.getName() + "." + field.getName());
			if (next == start) {
				path.add(start.getName());
				return path;
			}
			if (!visited.contains(next) && pathBackTo(start, next, path, visited) != null) {
				return path;
			}
			path.remove(path.size() - 1);
		}
		return null;
	}

	private void reportDuplicates(Iterable<? extends NamedElement> elements, String scopeName) {
		for (UniqueNames.Duplicate duplicate : UniqueNames.duplicates(elements)) {
			EObject element = duplicate.element();
			error(duplicate.message(scopeName), element, RobolanesPackage.Literals.NAMED_ELEMENT__NAME, IssueCodes.DUPLICATE_NAME);
		}
	}
}
