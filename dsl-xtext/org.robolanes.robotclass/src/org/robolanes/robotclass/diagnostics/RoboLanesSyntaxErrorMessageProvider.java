package org.robolanes.robotclass.diagnostics;

import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.eclipse.xtext.nodemodel.SyntaxErrorMessage;
import org.eclipse.xtext.parser.antlr.SyntaxErrorMessageProvider;
import org.robolanes.analysis.IssueCodes;

/**
 * Syntax errors of both RoboLanes languages, with the stable code {@code syntax-error} and in words
 * rather than ANTLR token names ({@code expecting RULE_ID} becomes {@code expecting a name}; a file
 * that stops in the middle of something, most often a missing '}', says that it ends too early; a
 * character outside ASCII, most often a letter in a name, says which one and what names are made of).
 */
public class RoboLanesSyntaxErrorMessageProvider extends SyntaxErrorMessageProvider {

	private static final Pattern TOKEN_NAME = Pattern.compile("RULE_(ID|INT|STRING)|<EOF>|EOF");
	private static final Pattern AT_END = Pattern.compile("(?:mismatched|no viable alternative at) input '<EOF>'( expecting .*)?");
	private static final Pattern FOREIGN = Pattern.compile("(?:mismatched|extraneous) input '([^\\x00-\\x7F]+)'.*");

	@Override
	public SyntaxErrorMessage getSyntaxErrorMessage(IParserErrorContext context) {
		return new SyntaxErrorMessage(inWords(context.getDefaultMessage()), IssueCodes.SYNTAX_ERROR);
	}

	@Override
	public SyntaxErrorMessage getSyntaxErrorMessage(IValueConverterErrorContext context) {
		SyntaxErrorMessage message = super.getSyntaxErrorMessage(context);
		return new SyntaxErrorMessage(message.getMessage(), IssueCodes.SYNTAX_ERROR);
	}

	static String inWords(String antlrMessage) {
		Matcher atEnd = AT_END.matcher(antlrMessage);
		if (atEnd.matches()) {
			return "the file ends too early" + (atEnd.group(1) == null ? "" : ":" + tokensInWords(atEnd.group(1)));
		}
		Matcher foreign = FOREIGN.matcher(antlrMessage);
		if (foreign.matches()) {
			return String.format("'%s' (U+%04X) cannot be written here: names use only a-z, A-Z, 0-9 and _ (they become names in generated"
					+ " code); other text goes in quotes", foreign.group(1), foreign.group(1).codePointAt(0));
		}
		return tokensInWords(antlrMessage);
	}

	private static String tokensInWords(String antlrMessage) {
		Matcher matcher = TOKEN_NAME.matcher(antlrMessage);
		StringBuilder words = new StringBuilder();
		while (matcher.find()) {
			String replacement = switch (matcher.group()) {
				case "RULE_ID" -> "a name";
				case "RULE_INT" -> "a whole number";
				case "RULE_STRING" -> "a quoted string";
				default -> "the end of the file";
			};
			matcher.appendReplacement(words, replacement);
		}
		matcher.appendTail(words);
		return words.toString();
	}
}
