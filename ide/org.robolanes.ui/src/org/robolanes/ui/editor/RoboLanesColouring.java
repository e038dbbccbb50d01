package org.robolanes.ui.editor;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.jface.text.DocumentEvent;
import org.eclipse.jface.text.IDocument;
import org.eclipse.jface.text.IRegion;
import org.eclipse.jface.text.ITypedRegion;
import org.eclipse.jface.text.Region;
import org.eclipse.jface.text.TextAttribute;
import org.eclipse.jface.text.TextPresentation;
import org.eclipse.jface.text.presentation.IPresentationDamager;
import org.eclipse.jface.text.presentation.IPresentationRepairer;
import org.eclipse.swt.custom.StyleRange;
import org.eclipse.xtext.AbstractRule;
import org.eclipse.xtext.Keyword;
import org.eclipse.xtext.RuleCall;
import org.eclipse.xtext.TerminalRule;
import org.eclipse.xtext.ide.editor.syntaxcoloring.ISemanticHighlightingCalculator;
import org.eclipse.xtext.nodemodel.ILeafNode;
import org.eclipse.xtext.parser.IParseResult;
import org.eclipse.xtext.util.CancelIndicator;
import org.robolanes.ui.languages.ParsedText;

/**
 * Colours the whole document on every change: RoboLanes files are small, and a name's colour can
 * change with text far away (a declaration). Grammar tokens come from the node model, names from the
 * IDE services' semantic highlighting, which wins where both apply.
 */
final class RoboLanesColouring implements IPresentationDamager, IPresentationRepairer {

	private IDocument document;

	@Override
	public void setDocument(IDocument document) {
		this.document = document;
	}

	@Override
	public IRegion getDamageRegion(ITypedRegion partition, DocumentEvent event, boolean documentPartitioningChanged) {
		return new Region(0, event.getDocument().getLength());
	}

	@Override
	public void createPresentation(TextPresentation presentation, ITypedRegion damage) {
		ParsedText parsed = EditorFiles.parse(document);
		IParseResult result = parsed == null ? null : parsed.resource().getParseResult();
		if (result == null || result.getRootNode() == null) {
			return;
		}
		for (ILeafNode leaf : result.getRootNode().getLeafNodes()) {
			TextAttribute style = grammarStyle(leaf);
			if (style != null && leaf.getLength() > 0) {
				presentation.addStyleRange(range(leaf.getOffset(), leaf.getLength(), style));
			}
		}
		List<StyleRange> names = new ArrayList<>();
		parsed.service(ISemanticHighlightingCalculator.class).provideHighlightingFor(parsed.resource(), (offset, length, ids) -> {
			TextAttribute style = Styles.semantic(ids);
			if (style != null && length > 0) {
				names.add(range(offset, length, style));
			}
		}, CancelIndicator.NullImpl);
		names.forEach(presentation::replaceStyleRange);
	}

	private static TextAttribute grammarStyle(ILeafNode leaf) {
		if (leaf.getGrammarElement() instanceof Keyword keyword) {
			return Character.isLetter(keyword.getValue().charAt(0)) ? Styles.KEYWORD : null;
		}
		AbstractRule rule = leaf.getGrammarElement() instanceof RuleCall call ? call.getRule()
				: leaf.getGrammarElement() instanceof TerminalRule terminal ? terminal : null;
		if (rule == null) {
			return null;
		}
		return switch (rule.getName()) {
			case "ML_COMMENT", "SL_COMMENT" -> Styles.COMMENT;
			case "STRING" -> Styles.STRING;
			case "INT" -> Styles.NUMBER;
			default -> null;
		};
	}

	private static StyleRange range(int offset, int length, TextAttribute style) {
		return new StyleRange(offset, length, style.getForeground(), style.getBackground(), style.getStyle());
	}
}
