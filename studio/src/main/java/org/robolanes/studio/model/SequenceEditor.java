package org.robolanes.studio.model;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.function.Consumer;

import org.eclipse.xtext.formatting2.regionaccess.ITextReplacement;
import org.eclipse.xtext.ide.serializer.IChangeSerializer;
import org.eclipse.xtext.ide.serializer.ITextDocumentChange;
import org.robolanes.Sequence;

/**
 * Turns a change of the sequence model into the new text of its file: only the changed regions are
 * rewritten, so comments and the layout of everything else stay as the user wrote them; references
 * follow renames. Changes of whole actions (what the diagram does) take the quick way of
 * {@link ActionLineEditor}; any other goes through Xtext's change serializer.
 */
public final class SequenceEditor {

	private SequenceEditor() {
	}

	/**
	 * The text of the document after {@code change}. The document's model is changed on the way, so
	 * the caller must hand the returned text to the document ({@link LanesDocument#edited}) or parse
	 * the old one again ({@link LanesDocument#reparse}).
	 */
	public static String edit(LanesDocument document, Consumer<Sequence> change) {
		document.ensureParsed();
		return ActionLineEditor.edit(document, change).orElseGet(() -> serialized(document, change));
	}

	private static String serialized(LanesDocument document, Consumer<Sequence> change) {
		IChangeSerializer serializer = LanesLanguage.injector().getInstance(IChangeSerializer.class);
		serializer.addModification(document.resource(), resource -> change.accept((Sequence) resource.getContents().get(0)));
		List<ITextReplacement> replacements = new ArrayList<>();
		serializer.applyModifications(textChange -> {
			if (textChange instanceof ITextDocumentChange documentChange) {
				replacements.addAll(documentChange.getReplacements());
			}
		});
		// Offsets refer to the old text: apply from the end so that earlier ones stay valid.
		replacements.sort(Comparator.comparingInt(ITextReplacement::getOffset).reversed());
		StringBuilder text = new StringBuilder(document.text());
		for (ITextReplacement replacement : replacements) {
			text.replace(replacement.getOffset(), replacement.getEndOffset(), replacement.getReplacementText());
		}
		return text.toString();
	}
}
