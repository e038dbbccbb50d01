package org.robolanes.design.services;

import java.math.BigDecimal;
import java.util.stream.Collectors;

import org.eclipse.emf.ecore.EObject;
import org.robolanes.Action;
import org.robolanes.Argument;
import org.robolanes.BoolLiteral;
import org.robolanes.Expression;
import org.robolanes.FieldAccess;
import org.robolanes.FieldValue;
import org.robolanes.FloatLiteral;
import org.robolanes.IntLiteral;
import org.robolanes.NamedElement;
import org.robolanes.StringLiteral;
import org.robolanes.StructLiteral;
import org.robolanes.Variable;
import org.robolanes.VariableReference;

/**
 * Model elements written as the sequence language writes them, for diagram labels. What does not
 * resolve shows as {@code ?}, so that a diagram of a broken file still draws.
 */
final class Notation {

	private Notation() {
	}

	static String call(Action action) {
		String arguments = action.getArguments().stream().map(Notation::argument).collect(Collectors.joining(", "));
		return nameOf(action.getDefinition()) + "(" + arguments + ")" + (action.getResult() == null ? "" : " -> " + nameOf(action.getResult()));
	}

	static String variable(Variable variable) {
		return variable.getName() + ": " + nameOf(variable.getType())
				+ (variable.getInitialValue() == null ? "" : " = " + expression(variable.getInitialValue()));
	}

	private static String argument(Argument argument) {
		return nameOf(argument.getParameter()) + " = " + expression(argument.getValue());
	}

	private static String expression(Expression expression) {
		return switch (expression) {
			case VariableReference reference -> nameOf(reference.getVariable());
			case FieldAccess access -> expression(access.getReceiver()) + "." + nameOf(access.getField());
			case IntLiteral literal -> Integer.toString(literal.getValue());
			case FloatLiteral literal -> floatText(literal.getValue());
			case BoolLiteral literal -> Boolean.toString(literal.isValue());
			case StringLiteral literal -> '"' + literal.getValue() + '"';
			case StructLiteral literal -> literal.getFieldValues().stream().map(Notation::fieldValue).collect(Collectors.joining(", ", "{", "}"));
			case null, default -> "?";
		};
	}

	private static String fieldValue(FieldValue value) {
		return nameOf(value.getField()) + ": " + expression(value.getValue());
	}

	/** Always with a decimal point and never in exponent form, like the language's float literals. */
	private static String floatText(double value) {
		String plain = BigDecimal.valueOf(value).toPlainString();
		return plain.contains(".") ? plain : plain + ".0";
	}

	private static String nameOf(EObject element) {
		return element instanceof NamedElement named && !element.eIsProxy() ? named.getName() : "?";
	}
}
