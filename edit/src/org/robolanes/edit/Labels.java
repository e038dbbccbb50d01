package org.robolanes.edit;

import java.math.BigDecimal;
import java.util.stream.Collectors;

import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Argument;
import org.robolanes.BoolLiteral;
import org.robolanes.Duration;
import org.robolanes.Expression;
import org.robolanes.FieldAccess;
import org.robolanes.FloatLiteral;
import org.robolanes.IntLiteral;
import org.robolanes.Parameter;
import org.robolanes.StringLiteral;
import org.robolanes.StructLiteral;
import org.robolanes.Variable;
import org.robolanes.VariableReference;
import org.robolanes.analysis.Types;

/**
 * How model elements read in diagrams and pictures: an action's call as
 * {@code MoveTo(target = cup) -> arrived}, a variable as {@code cup: Vector3 = {x: 1.2, ...}}.
 * Unresolved names show as {@code ?}: a diagram of a broken file still draws.
 */
public final class Labels {

	private Labels() {
	}

	/** {@code MoveTo(target = cup) -> arrived}: the definition's name, the arguments, the result. */
	public static String call(Action action) {
		ActionDefinition definition = action.getDefinition();
		return (definition == null || definition.eIsProxy() ? "?" : definition.getName()) + argumentsAndResult(action);
	}

	/** {@code Base.MoveTo(target = cup) -> arrived}: the call as the sequence writes it. */
	public static String qualifiedCall(Action action) {
		return qualifiedDefinition(action) + argumentsAndResult(action);
	}

	private static String argumentsAndResult(Action action) {
		String arguments = action.getArguments().stream().map(Labels::argument).collect(Collectors.joining(", "));
		Variable result = action.getResult();
		return "(" + arguments + ")" + (result == null ? "" : " -> " + nameOf(result));
	}

	/** {@code Base.MoveTo}, or {@code ?} when the definition does not resolve. */
	public static String qualifiedDefinition(Action action) {
		ActionDefinition definition = action.getDefinition();
		if (definition == null || definition.eIsProxy() || definition.getResource() == null) {
			return "?";
		}
		return definition.getResource().getName() + "." + definition.getName();
	}

	/** {@code MoveTo(target: Vector3): bool}: what a resource offers, as its palette and empty lanes show it. */
	public static String signature(ActionDefinition definition) {
		return definition.getName() + parametersAndResult(definition);
	}

	/** {@code Base.MoveTo(target: Vector3): bool}: the action as a sequence calls it. */
	public static String qualifiedSignature(ActionDefinition definition) {
		return (definition.getResource() == null ? "" : definition.getResource().getName() + ".") + signature(definition);
	}

	/** {@code target: Vector3} */
	public static String parameter(Parameter parameter) {
		return parameter.getName() + ": " + Types.nameOf(parameter.getType());
	}

	/** {@code (target: Vector3): bool}: the signature without the action's name. */
	public static String parametersAndResult(ActionDefinition definition) {
		String parameters = definition.getParameters().stream().map(Labels::parameter).collect(Collectors.joining(", "));
		return "(" + parameters + ")" + (definition.getReturnType() == null ? "" : ": " + Types.nameOf(definition.getReturnType()));
	}

	/** {@code 2 s}, {@code 0.5 .. 3 s}: a duration as both languages write it. */
	public static String duration(Duration duration) {
		return decimal(duration.getMinimum()) + (duration.isSetMaximum() ? " .. " + decimal(duration.getMaximum()) : "") + " "
				+ duration.getUnit().getLiteral();
	}

	/** {@code 2}, {@code 0.5}: a number without trailing zeros or an exponent. */
	public static String decimal(double value) {
		return BigDecimal.valueOf(value).stripTrailingZeros().toPlainString();
	}

	/**
	 * {@code 0.5}, {@code 0.00001}, {@code 10000000000.0}: a float as the sequence language writes it,
	 * which has no exponent form and always a decimal point.
	 */
	public static String floatLiteral(double value) {
		String plain = decimal(value);
		return plain.contains(".") ? plain : plain + ".0";
	}

	/** {@code cup: Vector3 = {x: 1.2, y: 0.4, z: 0.8}} */
	public static String variable(Variable variable) {
		return variable.getName() + ": " + Types.nameOf(variable.getType())
				+ (variable.getInitialValue() == null ? "" : " = " + expression(variable.getInitialValue()));
	}

	private static String argument(Argument argument) {
		Parameter parameter = argument.getParameter();
		return (parameter == null || parameter.eIsProxy() ? "?" : parameter.getName()) + " = " + expression(argument.getValue());
	}

	/** A value as the sequence language writes it. */
	public static String expression(Expression expression) {
		if (expression instanceof VariableReference reference) {
			return nameOf(reference.getVariable());
		}
		if (expression instanceof FieldAccess access) {
			return expression(access.getReceiver()) + "." + (access.getField() == null || access.getField().eIsProxy() ? "?" : access.getField().getName());
		}
		if (expression instanceof IntLiteral literal) {
			return Integer.toString(literal.getValue());
		}
		if (expression instanceof FloatLiteral literal) {
			return floatLiteral(literal.getValue());
		}
		if (expression instanceof BoolLiteral literal) {
			return Boolean.toString(literal.isValue());
		}
		if (expression instanceof StringLiteral literal) {
			return '"' + literal.getValue() + '"';
		}
		if (expression instanceof StructLiteral literal) {
			return literal.getFieldValues().stream()
					.map(v -> (v.getField() == null || v.getField().eIsProxy() ? "?" : v.getField().getName()) + ": " + expression(v.getValue()))
					.collect(Collectors.joining(", ", "{", "}"));
		}
		return "?";
	}

	private static String nameOf(Variable variable) {
		return variable == null || variable.eIsProxy() ? "?" : variable.getName();
	}
}
