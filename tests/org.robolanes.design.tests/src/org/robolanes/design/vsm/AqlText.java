package org.robolanes.design.vsm;

import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The parts of an AQL expression the checker compares with the meta-model and the services, read
 * from its text with string literals blanked out: navigations ({@code self.robotClass}, {@code a.lane}),
 * calls ({@code self.callLabel()}, {@code ->select(a | ...)}) and type literals ({@code robolanes::Action}).
 */
final class AqlText {

	/** {@code receiver.feature}; the receiver is the identifier before the dot, or {@code )} after a call. */
	record Navigation(String receiver, String feature) {
	}

	/** {@code .name(...)} or {@code ->name(...)} with its number of arguments, the receiver not counted. */
	record Call(String name, int arguments) {
	}

	record TypeLiteral(String packageName, String className) {
	}

	private static final Pattern NAVIGATION = Pattern.compile("\\.\\s*([A-Za-z_]\\w*)(?!\\w|\\s*\\()");
	private static final Pattern CALL = Pattern.compile("(?:\\.|->)\\s*([A-Za-z_]\\w*)\\s*\\(");
	private static final Pattern TYPE_LITERAL = Pattern.compile("([A-Za-z_]\\w*)::([A-Za-z_]\\w*)");

	private final String text;

	AqlText(String expression) {
		this.text = withoutStrings(expression);
	}

	List<Navigation> navigations() {
		List<Navigation> navigations = new ArrayList<>();
		Matcher matcher = NAVIGATION.matcher(text);
		while (matcher.find()) {
			navigations.add(new Navigation(receiverBefore(matcher.start()), matcher.group(1)));
		}
		return navigations;
	}

	List<Call> calls() {
		List<Call> calls = new ArrayList<>();
		Matcher matcher = CALL.matcher(text);
		while (matcher.find()) {
			calls.add(new Call(matcher.group(1), argumentsFrom(matcher.end())));
		}
		return calls;
	}

	List<TypeLiteral> typeLiterals() {
		List<TypeLiteral> literals = new ArrayList<>();
		Matcher matcher = TYPE_LITERAL.matcher(text);
		while (matcher.find()) {
			literals.add(new TypeLiteral(matcher.group(1), matcher.group(2)));
		}
		return literals;
	}

	private String receiverBefore(int dot) {
		int end = dot;
		while (end > 0 && Character.isWhitespace(text.charAt(end - 1))) {
			end--;
		}
		if (end > 0 && text.charAt(end - 1) == ')') {
			return ")";
		}
		int start = end;
		while (start > 0 && (Character.isLetterOrDigit(text.charAt(start - 1)) || text.charAt(start - 1) == '_')) {
			start--;
		}
		return text.substring(start, end);
	}

	/** Counts the top-level arguments of the call whose opening parenthesis ends just before {@code from}. */
	private int argumentsFrom(int from) {
		int depth = 1;
		int commas = 0;
		boolean empty = true;
		for (int i = from; i < text.length() && depth > 0; i++) {
			char c = text.charAt(i);
			if (c == '(') {
				depth++;
			} else if (c == ')') {
				depth--;
			} else if (c == ',' && depth == 1) {
				commas++;
			}
			if (depth > 0 && !Character.isWhitespace(c)) {
				empty = false;
			}
		}
		return empty ? 0 : commas + 1;
	}

	/** AQL strings are in single quotes, with backslash escapes; their content becomes blanks. */
	private static String withoutStrings(String expression) {
		StringBuilder result = new StringBuilder(expression.length());
		boolean inString = false;
		for (int i = 0; i < expression.length(); i++) {
			char c = expression.charAt(i);
			if (inString && c == '\\' && i + 1 < expression.length()) {
				result.append("  ");
				i++;
			} else if (c == '\'') {
				inString = !inString;
				result.append(c);
			} else {
				result.append(inString ? ' ' : c);
			}
		}
		return result.toString();
	}
}
