package org.robolanes.analysis;

import java.util.List;
import java.util.Locale;

import org.eclipse.emf.ecore.EObject;
import org.robolanes.Argument;
import org.robolanes.BoolLiteral;
import org.robolanes.DataType;
import org.robolanes.Expression;
import org.robolanes.FieldAccess;
import org.robolanes.FieldValue;
import org.robolanes.FloatLiteral;
import org.robolanes.IntLiteral;
import org.robolanes.PrimitiveKind;
import org.robolanes.PrimitiveType;
import org.robolanes.StringLiteral;
import org.robolanes.StructLiteral;
import org.robolanes.StructType;
import org.robolanes.Variable;
import org.robolanes.VariableReference;

/**
 * The type rules of sequences: what type an expression has, what type a place expects, and which
 * values fit where. The only conversion is int to float.
 */
public final class Types {

	private Types() {
	}

	/**
	 * The declared type of a variable or field expression, or {@code null} for literals and for
	 * references that do not resolve. Literals are judged by {@link #fits(DataType, Expression)}.
	 */
	public static DataType declaredTypeOf(Expression expression) {
		if (expression instanceof VariableReference reference) {
			Variable variable = reference.getVariable();
			return variable == null || variable.eIsProxy() ? null : resolved(variable.getType());
		}
		if (expression instanceof FieldAccess access) {
			return access.getField() == null || access.getField().eIsProxy() ? null : resolved(access.getField().getType());
		}
		return null;
	}

	/** The type a value is expected to have where it stands, or {@code null} if that is unknown. */
	public static DataType expectedTypeOf(Expression expression) {
		return expectedTypeIn(expression.eContainer());
	}

	/**
	 * The type a value written into {@code container} (an argument, a variable's initial value, a
	 * field value) is expected to have, or {@code null} if that is unknown.
	 */
	public static DataType expectedTypeIn(EObject container) {
		if (container instanceof Argument argument) {
			return argument.getParameter() == null || argument.getParameter().eIsProxy() ? null
					: resolved(argument.getParameter().getType());
		}
		if (container instanceof Variable variable) {
			return resolved(variable.getType());
		}
		if (container instanceof FieldValue fieldValue) {
			return fieldValue.getField() == null || fieldValue.getField().eIsProxy() ? null
					: resolved(fieldValue.getField().getType());
		}
		return null;
	}

	/** The struct a struct literal builds, from where it stands; {@code null} if unknown or not a struct. */
	public static StructType structOf(StructLiteral literal) {
		return expectedTypeOf(literal) instanceof StructType struct ? struct : null;
	}

	/**
	 * Whether a value may be used where {@code expected} is required. Unknown types (unresolved
	 * references) fit anywhere, so that one broken name is reported once, as a linking error.
	 */
	public static boolean fits(DataType expected, Expression value) {
		if (expected == null) {
			return true;
		}
		if (value instanceof IntLiteral) {
			return isPrimitive(expected, PrimitiveKind.INT) || isPrimitive(expected, PrimitiveKind.FLOAT);
		}
		if (value instanceof FloatLiteral) {
			return isPrimitive(expected, PrimitiveKind.FLOAT);
		}
		if (value instanceof BoolLiteral) {
			return isPrimitive(expected, PrimitiveKind.BOOL);
		}
		if (value instanceof StringLiteral) {
			return isPrimitive(expected, PrimitiveKind.STRING);
		}
		if (value instanceof StructLiteral) {
			return expected instanceof StructType;
		}
		DataType actual = declaredTypeOf(value);
		return actual == null || isAssignable(expected, actual);
	}

	/** Whether a value of type {@code from} may be stored where {@code to} is required. */
	public static boolean isAssignable(DataType to, DataType from) {
		if (to == null || from == null) {
			return true;
		}
		if (to instanceof PrimitiveType target && from instanceof PrimitiveType source) {
			return target.getKind() == source.getKind()
					|| target.getKind() == PrimitiveKind.FLOAT && source.getKind() == PrimitiveKind.INT;
		}
		return to == from;
	}

	/** Whether {@code type} is the primitive type of the given kind. */
	public static boolean isPrimitive(DataType type, PrimitiveKind kind) {
		return type instanceof PrimitiveType primitive && primitive.getKind() == kind;
	}

	/** A type's name as users write it; {@code ?} when it is missing or does not resolve. */
	public static String nameOf(DataType type) {
		return type == null || type.eIsProxy() ? "?" : type.getName();
	}

	/** How a value reads in a message: {@code variable 'cup' of type Vector3}, {@code float literal 1.5}. */
	public static String describe(Expression value) {
		if (value instanceof VariableReference reference && reference.getVariable() != null) {
			return "variable '" + reference.getVariable().getName() + "' of type " + nameOf(declaredTypeOf(value));
		}
		if (value instanceof FieldAccess access && access.getField() != null) {
			return "field '" + access.getField().getName() + "' of type " + nameOf(declaredTypeOf(value));
		}
		if (value instanceof IntLiteral literal) {
			return "int literal " + literal.getValue();
		}
		if (value instanceof FloatLiteral literal) {
			return "float literal " + literal.getValue();
		}
		if (value instanceof BoolLiteral literal) {
			return "bool literal " + literal.isValue();
		}
		if (value instanceof StringLiteral) {
			return "string literal";
		}
		if (value instanceof StructLiteral) {
			return "struct literal";
		}
		return value.eClass().getName().toLowerCase(Locale.ROOT);
	}

	/** The names of a struct's fields, in declaration order. */
	public static List<String> fieldNames(StructType struct) {
		return struct.getFields().stream().map(field -> field.getName()).toList();
	}

	private static DataType resolved(DataType type) {
		return type == null || type.eIsProxy() ? null : type;
	}
}
