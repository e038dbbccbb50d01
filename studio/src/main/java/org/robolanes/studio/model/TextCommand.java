package org.robolanes.studio.model;

import org.eclipse.emf.common.command.AbstractCommand;

/**
 * One edit of the diagram on GLSP's command stack: the document's text before and after. Undo and
 * redo swap the text (the document has its model ready, or parses it), which is exactly right
 * whatever the edit was.
 */
public final class TextCommand extends AbstractCommand {

	private final LanesDocument document;
	private final String before;
	private final String after;
	/**
	 * The edit, until executed: its recorded change refers to elements of the model, and kept on the
	 * command stack it would keep every model a later parse replaces.
	 */
	private SequenceEditor.Edit edit;

	public TextCommand(String label, LanesDocument document, String before, SequenceEditor.Edit edit) {
		super(label);
		this.document = document;
		this.before = before;
		this.after = edit.text();
		this.edit = edit;
	}

	@Override
	protected boolean prepare() {
		return true;
	}

	/** The edit has changed the model already (see {@link SequenceEditor}): only the text is taken. */
	@Override
	public void execute() {
		document.edited(edit);
		edit = null;
	}

	@Override
	public void undo() {
		document.setText(before);
	}

	@Override
	public void redo() {
		document.setText(after);
	}
}
