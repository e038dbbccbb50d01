package org.robolanes.ui.editor;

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
import org.eclipse.xtext.ide.editor.syntaxcoloring.ISemanticHighlightingCalculator;
import org.eclipse.xtext.util.CancelIndicator;
import org.robolanes.ui.languages.ParsedText;

/**
 * Colours the whole document on every change, from the IDE services' semantic highlighting (keywords,
 * comments, literals, and names by what they stand for): RoboLanes files are small, and a name's
 * colour can change with text far away (its declaration).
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
		if (parsed == null) {
			return;
		}
		parsed.service(ISemanticHighlightingCalculator.class).provideHighlightingFor(parsed.resource(), (offset, length, ids) -> {
			TextAttribute style = Styles.semantic(ids);
			if (style != null && length > 0) {
				presentation.replaceStyleRange(new StyleRange(offset, length, style.getForeground(), style.getBackground(), style.getStyle()));
			}
		}, CancelIndicator.NullImpl);
	}
}
