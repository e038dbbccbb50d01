package org.robolanes.ui.editor;

import java.util.stream.Collectors;

import org.eclipse.jface.text.IRegion;
import org.eclipse.jface.text.ITextHover;
import org.eclipse.jface.text.ITextViewer;
import org.eclipse.jface.text.Region;
import org.eclipse.lsp4j.Hover;
import org.eclipse.lsp4j.HoverParams;
import org.eclipse.lsp4j.MarkupContent;
import org.eclipse.lsp4j.TextDocumentIdentifier;
import org.eclipse.xtext.ide.server.hover.IHoverService;
import org.eclipse.xtext.util.CancelIndicator;
import org.robolanes.ui.languages.ParsedText;

/**
 * Hovers from the languages' IDE services (an action's signature, a variable's type): the language
 * server's hover text, shown as plain text because the generic editor's hover is not a Markdown view.
 */
public class RoboLanesTextHover implements ITextHover {

	@Override
	public String getHoverInfo(ITextViewer viewer, IRegion region) {
		ParsedText parsed = EditorFiles.parse(viewer.getDocument());
		if (parsed == null) {
			return null;
		}
		HoverParams params = new HoverParams(new TextDocumentIdentifier(parsed.uri()), parsed.document().getPosition(region.getOffset()));
		Hover hover = parsed.service(IHoverService.class).hover(parsed.document(), parsed.resource(), params, CancelIndicator.NullImpl);
		if (hover == null || hover.getContents() == null || !hover.getContents().isRight()) {
			return null;
		}
		return plainText(hover.getContents().getRight());
	}

	/** Markdown as text: code fences dropped, the code inside kept. */
	static String plainText(MarkupContent content) {
		String text = content.getValue().lines().filter(line -> !line.startsWith("```")).collect(Collectors.joining("\n")).strip();
		return text.isEmpty() ? null : text;
	}

	@Override
	public IRegion getHoverRegion(ITextViewer viewer, int offset) {
		return new Region(offset, 0);
	}
}
