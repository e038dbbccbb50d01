package org.robolanes.edit;

import java.util.ArrayList;
import java.util.List;

import org.robolanes.Action;
import org.robolanes.Argument;
import org.robolanes.DataType;
import org.robolanes.Expression;
import org.robolanes.Field;
import org.robolanes.FieldValue;
import org.robolanes.Parameter;
import org.robolanes.PrimitiveKind;
import org.robolanes.PrimitiveType;
import org.robolanes.RobolanesFactory;
import org.robolanes.Sequence;
import org.robolanes.StructLiteral;
import org.robolanes.StructType;
import org.robolanes.Variable;
import org.robolanes.VariableReference;
import org.robolanes.analysis.Types;

/** Values the lane diagrams (studio and Sirius viewpoint) put into calls: defaults for new actions, and what a user picks or types. */
public final class Values {

	private static final RobolanesFactory MODEL = RobolanesFactory.eINSTANCE;

	private Values() {
	}

	/** The variables whose values a parameter of this type accepts. */
	public static List<Variable> choices(Sequence sequence, DataType type) {
		return sequence.getVariables().stream().filter(v -> v.getType() != null && Types.isAssignable(type, v.getType())).toList();
	}

	/** A variable of the parameter's type if the sequence has one, else the type's zero value. */
	public static Expression defaultFor(DataType type, Sequence sequence) {
		List<Variable> choices = choices(sequence, type);
		return choices.isEmpty() ? zero(type, new ArrayList<>()) : reference(choices.get(0));
	}

	/** Binds every parameter of the action's definition to its {@link #defaultFor default}: a new action that saves as valid text. */
	public static void bindEveryParameter(Action action, Sequence sequence) {
		for (Parameter parameter : action.getDefinition().getParameters()) {
			Argument argument = MODEL.createArgument();
			argument.setParameter(parameter);
			argument.setValue(defaultFor(parameter.getType(), sequence));
			action.getArguments().add(argument);
		}
	}

	public static VariableReference reference(Variable variable) {
		VariableReference reference = MODEL.createVariableReference();
		reference.setVariable(variable);
		return reference;
	}

	private static Expression zero(DataType type, List<StructType> enclosing) {
		if (type instanceof StructType struct && !enclosing.contains(struct)) {
			enclosing.add(struct);
			StructLiteral literal = MODEL.createStructLiteral();
			for (Field field : struct.getFields()) {
				FieldValue value = MODEL.createFieldValue();
				value.setField(field);
				value.setValue(zero(field.getType(), enclosing));
				literal.getFieldValues().add(value);
			}
			enclosing.remove(struct);
			return literal;
		}
		PrimitiveKind kind = type instanceof PrimitiveType primitive ? primitive.getKind() : PrimitiveKind.INT;
		return switch (kind) {
			case FLOAT -> MODEL.createFloatLiteral();
			case BOOL -> MODEL.createBoolLiteral();
			case STRING -> {
				var literal = MODEL.createStringLiteral();
				literal.setValue("");
				yield literal;
			}
			default -> MODEL.createIntLiteral();
		};
	}

	/**
	 * What a user typed for a parameter of a primitive type: a literal of that type, or null when
	 * the text is not one (a struct value is chosen as a variable, never typed).
	 */
	public static Expression literal(DataType type, String text) {
		if (!(type instanceof PrimitiveType primitive)) {
			return null;
		}
		String value = text.strip();
		try {
			switch (primitive.getKind()) {
				case INT -> {
					var literal = MODEL.createIntLiteral();
					literal.setValue(Integer.parseInt(value));
					return literal;
				}
				case FLOAT -> {
					var literal = MODEL.createFloatLiteral();
					literal.setValue(Double.parseDouble(value));
					return Double.isFinite(literal.getValue()) ? literal : null;
				}
				case BOOL -> {
					if (!value.equals("true") && !value.equals("false")) {
						return null;
					}
					var literal = MODEL.createBoolLiteral();
					literal.setValue(value.equals("true"));
					return literal;
				}
				default -> {
					var literal = MODEL.createStringLiteral();
					literal.setValue(value.length() >= 2 && value.startsWith("\"") && value.endsWith("\"") ? value.substring(1, value.length() - 1) : value);
					return literal;
				}
			}
		} catch (NumberFormatException notANumber) {
			return null;
		}
	}
}
