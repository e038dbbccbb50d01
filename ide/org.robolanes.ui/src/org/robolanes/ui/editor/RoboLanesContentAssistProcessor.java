package org.robolanes.ui.editor;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.jface.text.ITextViewer;
import org.eclipse.jface.text.contentassist.CompletionProposal;
import org.eclipse.jface.text.contentassist.ICompletionProposal;
import org.eclipse.jface.text.contentassist.IContentAssistProcessor;
import org.eclipse.jface.text.contentassist.IContextInformation;
import org.eclipse.jface.text.contentassist.IContextInformationValidator;
import org.eclipse.lsp4j.CompletionItem;
import org.eclipse.lsp4j.CompletionParams;
import org.eclipse.lsp4j.TextDocumentIdentifier;
import org.eclipse.lsp4j.TextEdit;
import org.eclipse.xtext.ide.server.Document;
import org.eclipse.xtext.ide.server.contentassist.ContentAssistService;
import org.eclipse.xtext.util.CancelIndicator;
import org.robolanes.ui.languages.ParsedText;

/**
 * Content assist from the languages' IDE services: the proposals the language server sends, with
 * the same replaced range, turned into Eclipse proposals (keywords, resources, actions, parameters,
 * variables of the right type).
 */
public class RoboLanesContentAssistProcessor implements IContentAssistProcessor {

	@Override
	public ICompletionProposal[] computeCompletionProposals(ITextViewer viewer, int offset) {
		ParsedText parsed = EditorFiles.parse(viewer.getDocument());
		if (parsed == null) {
			return new ICompletionProposal[0];
		}
		Document document = parsed.document();
		CompletionParams params = new CompletionParams(new TextDocumentIdentifier(parsed.uri()), document.getPosition(offset));
		List<ICompletionProposal> proposals = new ArrayList<>();
		for (CompletionItem item : parsed.service(ContentAssistService.class)
				.createCompletionList(document, parsed.resource(), params, CancelIndicator.NullImpl).getItems()) {
			proposals.add(proposal(item, document, offset));
		}
		return proposals.toArray(ICompletionProposal[]::new);
	}

	private static ICompletionProposal proposal(CompletionItem item, Document document, int offset) {
		String text = item.getInsertText() != null ? item.getInsertText() : item.getLabel();
		int start = offset;
		int end = offset;
		if (item.getTextEdit() != null && item.getTextEdit().isLeft()) {
			TextEdit edit = item.getTextEdit().getLeft();
			text = edit.getNewText();
			start = document.getOffSet(edit.getRange().getStart());
			end = document.getOffSet(edit.getRange().getEnd());
		}
		String display = item.getDetail() == null || item.getDetail().isBlank() ? item.getLabel() : item.getLabel() + " : " + item.getDetail();
		String documentation = item.getDocumentation() == null ? null
				: item.getDocumentation().isLeft() ? item.getDocumentation().getLeft() : item.getDocumentation().getRight().getValue();
		return new CompletionProposal(text, start, end - start, text.length(), null, display, null, documentation);
	}

	@Override
	public IContextInformation[] computeContextInformation(ITextViewer viewer, int offset) {
		return null;
	}

	@Override
	public char[] getCompletionProposalAutoActivationCharacters() {
		return new char[] { '.' };
	}

	@Override
	public char[] getContextInformationAutoActivationCharacters() {
		return null;
	}

	@Override
	public String getErrorMessage() {
		return null;
	}

	@Override
	public IContextInformationValidator getContextInformationValidator() {
		return null;
	}
}
