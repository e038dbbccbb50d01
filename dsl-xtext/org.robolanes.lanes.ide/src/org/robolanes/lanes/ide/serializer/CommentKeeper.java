package org.robolanes.lanes.ide.serializer;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.regex.MatchResult;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Puts the comments of a rewritten stretch of text back where its author had them, with the line
 * break that ended the stretch. Xtext 2.42's
 * serializer loses a comment at the end of a line when it rewrites what stands before it (clearing
 * a result binding, removing the last dependency), and writes a comment above a line twice when it
 * rewrites that line's element (it keeps the old one and emits it again with the element).
 * Comments are matched by their exact text, so nothing in a string literal is taken for one.
 */
final class CommentKeeper {

	private static final Pattern TRAILING_WHITESPACE = Pattern.compile("\\s*\\z");

	private CommentKeeper() {
	}

	/**
	 * @param original  the stretch as it was
	 * @param comments  the comments it held, in order, each without its line break
	 * @param rewritten the stretch as the serializer wrote it
	 */
	static String keep(String original, List<String> comments, String rewritten) {
		String text = keepFinalLineBreak(original, rewritten);
		for (String comment : new LinkedHashSet<>(comments)) {
			int wanted = (int) comments.stream().filter(comment::equals).count();
			text = dropRepeats(text, comment, wanted);
			int missing = wanted - count(text, comment);
			for (int i = 0; i < missing; i++) {
				text = restoreAtLineEnd(original, comment, text);
			}
		}
		return text;
	}

	/**
	 * When the stretch ended a line, the rewritten one does too: otherwise whatever follows it (a
	 * comment of its own line, say) would be pulled up onto this line.
	 */
	private static String keepFinalLineBreak(String original, String rewritten) {
		Matcher ending = TRAILING_WHITESPACE.matcher(original);
		Matcher rewrittenEnding = TRAILING_WHITESPACE.matcher(rewritten);
		if (ending.find() && ending.group().contains("\n") && rewrittenEnding.find() && !rewrittenEnding.group().contains("\n")) {
			return rewritten.substring(0, rewrittenEnding.start()) + ending.group();
		}
		return rewritten;
	}

	/** Removes copies of a comment standing on lines of their own, beyond the number the original had. */
	private static String dropRepeats(String text, String comment, int wanted) {
		Pattern ownLine = Pattern.compile("(?m)^[ \\t]*" + Pattern.quote(comment) + "[ \\t]*\\R");
		String result = text;
		while (count(result, comment) > wanted) {
			MatchResult last = null;
			Matcher matcher = ownLine.matcher(result);
			while (matcher.find()) {
				last = matcher.toMatchResult();
			}
			if (last == null) {
				return result;
			}
			result = result.substring(0, last.start()) + result.substring(last.end());
		}
		return result;
	}

	/**
	 * A comment that ended a line goes back to the end of the rewritten line that starts the same way
	 * (the same action or variable name); if that line is gone, the comment went with it.
	 */
	private static String restoreAtLineEnd(String original, String comment, String text) {
		int at = original.indexOf(comment);
		int lineStart = original.lastIndexOf('\n', at) + 1;
		String head = lineHead(original.substring(lineStart, at));
		if (head.isEmpty()) {
			return text;
		}
		Matcher line = Pattern.compile("(?m)^[ \\t]*" + Pattern.quote(head) + ".*?(?=[ \\t]*$)").matcher(text);
		return line.find() ? text.substring(0, line.end()) + " " + comment + text.substring(line.end()) : text;
	}

	/** What identifies a line: its text up to the first ':' (an action's or a variable's name). */
	private static String lineHead(String code) {
		String trimmed = code.strip();
		int colon = trimmed.indexOf(':');
		return colon < 0 ? trimmed : trimmed.substring(0, colon + 1);
	}

	private static int count(String text, String part) {
		int n = 0;
		for (int i = text.indexOf(part); i >= 0; i = text.indexOf(part, i + part.length())) {
			n++;
		}
		return n;
	}
}
