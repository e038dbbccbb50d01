package org.robolanes.design.services;

import java.util.HashSet;
import java.util.Set;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Argument;
import org.robolanes.DataType;
import org.robolanes.Expression;
import org.robolanes.Field;
import org.robolanes.FieldValue;
import org.robolanes.NamedElement;
import org.robolanes.Parameter;
import org.robolanes.PrimitiveType;
import org.robolanes.RobolanesFactory;
import org.robolanes.Sequence;
import org.robolanes.StructLiteral;
import org.robolanes.StructType;

/** What an action created on the diagram gets before it can be written as text: a name and its arguments. */
final class NewActions {

	private static final RobolanesFactory MODEL = RobolanesFactory.eINSTANCE;

	private NewActions() {
	}

	static void complete(Action action) {
		ActionDefinition definition = action.getDefinition();
		if (action.getName() == null || action.getName().isEmpty()) {
			action.setName(freshName(action, definition));
		}
		if (definition == null || definition.eIsProxy()) {
			return;
		}
		Set<Parameter> bound = action.getArguments().stream().map(Argument::getParameter).collect(Collectors.toSet());
		for (Parameter parameter : definition.getParameters()) {
			Expression value = bound.contains(parameter) ? null : defaultValue(parameter.getType(), new HashSet<>());
			if (value != null) {
				Argument argument = MODEL.createArgument();
				argument.setParameter(parameter);
				argument.setValue(value);
				action.getArguments().add(argument);
			}
		}
	}

	/** {@code moveTo}, or {@code moveTo2}, ... for definition MoveTo: variables and actions share one namespace. */
	private static String freshName(Action action, ActionDefinition definition) {
		String base = definition == null || definition.eIsProxy() || definition.getName() == null || definition.getName().isEmpty()
				? "action"
				: Character.toLowerCase(definition.getName().charAt(0)) + definition.getName().substring(1);
		Sequence sequence = (Sequence) action.eContainer();
		Set<String> taken = Stream.concat(sequence.getVariables().stream(), sequence.getActions().stream())
				.map(NamedElement::getName).collect(Collectors.toSet());
		String name = base;
		for (int suffix = 2; taken.contains(name); suffix++) {
			name = base + suffix;
		}
		return name;
	}

	/**
	 * 0, 0.0, false, "" or a struct value with every field so set; null for a type that does not resolve
	 * or a struct that contains itself (both are errors the robot class reports already).
	 */
	private static Expression defaultValue(DataType type, Set<StructType> enclosing) {
		if (type instanceof PrimitiveType primitive && !type.eIsProxy()) {
			return switch (primitive.getKind()) {
				case INT -> MODEL.createIntLiteral();
				case FLOAT -> MODEL.createFloatLiteral();
				case BOOL -> MODEL.createBoolLiteral();
				case STRING -> {
					var literal = MODEL.createStringLiteral();
					literal.setValue("");
					yield literal;
				}
			};
		}
		if (type instanceof StructType struct && !type.eIsProxy() && enclosing.add(struct)) {
			StructLiteral literal = MODEL.createStructLiteral();
			for (Field field : struct.getFields()) {
				Expression value = defaultValue(field.getType(), enclosing);
				if (value == null) {
					return null;
				}
				FieldValue fieldValue = MODEL.createFieldValue();
				fieldValue.setField(field);
				fieldValue.setValue(value);
				literal.getFieldValues().add(fieldValue);
			}
			enclosing.remove(struct);
			return literal;
		}
		return null;
	}
}
