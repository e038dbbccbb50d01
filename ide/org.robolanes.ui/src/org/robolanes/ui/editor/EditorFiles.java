package org.robolanes.ui.editor;

import org.eclipse.core.filebuffers.FileBuffers;
import org.eclipse.core.filebuffers.ITextFileBuffer;
import org.eclipse.core.resources.IFile;
import org.eclipse.core.resources.ResourcesPlugin;
import org.eclipse.jface.text.IDocument;
import org.robolanes.ui.languages.ParsedText;

/** The workspace file behind an editor's document, and that document parsed. */
final class EditorFiles {

	private EditorFiles() {
	}

	/** Null for documents that are no workspace file (e.g. opened from outside the workspace). */
	static IFile fileOf(IDocument document) {
		ITextFileBuffer buffer = FileBuffers.getTextFileBufferManager().getTextFileBuffer(document);
		if (buffer == null || buffer.getLocation() == null) {
			return null;
		}
		IFile file = ResourcesPlugin.getWorkspace().getRoot().getFile(buffer.getLocation());
		return file.exists() ? file : null;
	}

	/** The document's current text parsed as its file; null when it has no RoboLanes workspace file. */
	static ParsedText parse(IDocument document) {
		IFile file = fileOf(document);
		return file == null ? null : ParsedText.of(file, document.get());
	}
}
