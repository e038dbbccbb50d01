package org.robolanes.robotclass.ide.hover;

import java.util.List;
import java.util.stream.Collectors;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.ide.server.hover.HoverService;
import org.robolanes.ActionDefinition;
import org.robolanes.DataType;
import org.robolanes.Duration;
import org.robolanes.Field;
import org.robolanes.Parameter;
import org.robolanes.PrimitiveType;
import org.robolanes.ResourceComponent;
import org.robolanes.RobotClass;
import org.robolanes.StructType;
import org.robolanes.analysis.Exclusions;
import org.robolanes.edit.Labels;
import org.robolanes.analysis.Types;

/**
 * A hover shows what a name stands for as its declaration reads, in a code block: an action's
 * signature and duration {@code Base.MoveTo(target: Vector3): bool duration 2 .. 6 s}, a parameter's
 * or field's type, a struct's fields; a {@code //} line says where it belongs. The element's documentation comment, if it has
 * one, follows (Xtext's default hover shows only that).
 */
public class RobotClassHoverService extends HoverService {

	@Override
	public String getContents(EObject element) {
		String documentation = super.getContents(element);
		String declaration = declaration(element);
		if (declaration == null) {
			return documentation;
		}
		return "```\n" + declaration + "\n```" + (documentation.isEmpty() ? "" : "\n\n" + documentation);
	}

	/** How the element reads where it is declared, or {@code null} when it is not a declaration. */
	protected String declaration(EObject element) {
		if (element instanceof ActionDefinition definition) {
			return Labels.qualifiedSignature(definition) + durationClause(definition.getDuration()) + exclusions(definition);
		}
		if (element instanceof Parameter parameter && parameter.eContainer() instanceof ActionDefinition definition) {
			return "// parameter of " + Labels.qualifiedSignature(definition) + "\n" + typed(parameter.getName(), parameter.getType());
		}
		if (element instanceof Field field && field.eContainer() instanceof StructType struct) {
			return "// field of " + struct.getName() + "\n" + typed(field.getName(), field.getType());
		}
		if (element instanceof StructType struct) {
			return block("struct " + struct.getName(), struct.getFields().stream().map(f -> typed(f.getName(), f.getType())).toList());
		}
		if (element instanceof ResourceComponent resource) {
			return block("resource " + resource.getName(),
					resource.getActions().stream().map(a -> "action " + Labels.signature(a) + durationClause(a.getDuration())).toList());
		}
		if (element instanceof RobotClass robotClass) {
			return "robot class " + robotClass.getName() + "\n// resources: "
					+ robotClass.getResources().stream().map(ResourceComponent::getName).collect(Collectors.joining(", "));
		}
		if (element instanceof PrimitiveType primitive) {
			return primitive.getName() + "\n// a primitive type";
		}
		return null;
	}

	/** {@code  duration 2 .. 6 s} as written after a signature or call, or nothing when there is no (valid) duration. */
	protected static String durationClause(Duration duration) {
		return duration == null || duration.getUnit() == null ? "" : " duration " + Labels.duration(duration);
	}

	/** The actions this one never overlaps with, whichever side declares it (the relation is symmetric). */
	private static String exclusions(ActionDefinition definition) {
		if (definition.getResource() == null || definition.getResource().getRobotClass() == null) {
			return "";
		}
		List<String> exclusive = definition.getResource().getRobotClass().getResources().stream()
				.flatMap(resource -> resource.getActions().stream()).filter(other -> Exclusions.exclusive(definition, other))
				.map(other -> other.getResource().getName() + "." + other.getName()).toList();
		return exclusive.isEmpty() ? "" : "\n// never at the same time as " + String.join(", ", exclusive);
	}

	private static String typed(String name, DataType type) {
		return name + ": " + Types.nameOf(type);
	}

	private static String block(String header, List<String> members) {
		return header + " {\n" + members.stream().map(member -> "    " + member + "\n").collect(Collectors.joining()) + "}";
	}
}
