package org.robolanes.ui.editor;

import java.util.Map;

import org.eclipse.jface.text.TextAttribute;
import org.eclipse.lsp4j.SemanticTokenTypes;
import org.eclipse.swt.SWT;
import org.eclipse.swt.graphics.Color;

/**
 * How RoboLanes text is coloured, by the semantic token types of the IDE services (as the language
 * server sends them): keywords, comments, literals, and names by what they stand for.
 */
final class Styles {

	private static final TextAttribute KEYWORD = new TextAttribute(new Color(127, 0, 85), null, SWT.BOLD);
	private static final TextAttribute COMMENT = new TextAttribute(new Color(63, 127, 95));
	private static final TextAttribute STRING = new TextAttribute(new Color(42, 0, 255));
	private static final TextAttribute NUMBER = new TextAttribute(new Color(125, 80, 0));

	private static final TextAttribute TYPE = new TextAttribute(new Color(0, 110, 110), null, SWT.BOLD);
	private static final TextAttribute ACTION = new TextAttribute(new Color(0, 0, 192), null, SWT.ITALIC);
	private static final TextAttribute VARIABLE = new TextAttribute(new Color(106, 62, 62));
	private static final TextAttribute PARAMETER = new TextAttribute(new Color(80, 80, 80), null, SWT.ITALIC);
	private static final TextAttribute MEMBER = new TextAttribute(new Color(0, 0, 192));

	private static final Map<String, TextAttribute> SEMANTIC = Map.ofEntries(
			Map.entry(SemanticTokenTypes.Class, TYPE), Map.entry(SemanticTokenTypes.Type, TYPE),
			Map.entry(SemanticTokenTypes.Struct, TYPE), Map.entry(SemanticTokenTypes.Enum, TYPE),
			Map.entry(SemanticTokenTypes.Interface, TYPE), Map.entry(SemanticTokenTypes.Namespace, TYPE),
			Map.entry(SemanticTokenTypes.Function, ACTION), Map.entry(SemanticTokenTypes.Method, ACTION),
			Map.entry(SemanticTokenTypes.Event, ACTION), Map.entry(SemanticTokenTypes.Variable, VARIABLE),
			Map.entry(SemanticTokenTypes.Parameter, PARAMETER), Map.entry(SemanticTokenTypes.Property, MEMBER),
			Map.entry(SemanticTokenTypes.EnumMember, MEMBER), Map.entry(SemanticTokenTypes.Comment, COMMENT),
			Map.entry(SemanticTokenTypes.Keyword, KEYWORD), Map.entry(SemanticTokenTypes.String, STRING),
			Map.entry(SemanticTokenTypes.Number, NUMBER));

	private Styles() {
	}

	/** The style of the first of the ids that has one; null if none. */
	static TextAttribute semantic(String... ids) {
		for (String id : ids) {
			TextAttribute style = SEMANTIC.get(id);
			if (style != null) {
				return style;
			}
		}
		return null;
	}
}
