package org.robolanes.ui.commands;

import org.eclipse.core.commands.ExecutionEvent;
import org.eclipse.core.resources.IFile;
import org.eclipse.core.runtime.Adapters;
import org.eclipse.jface.viewers.ISelection;
import org.eclipse.jface.viewers.IStructuredSelection;
import org.eclipse.ui.IEditorPart;
import org.eclipse.ui.IFileEditorInput;
import org.eclipse.ui.handlers.HandlerUtil;

/** The .lanes file a command is about: the one selected in a view, else the one in the active editor. */
final class SelectedSequence {

	private SelectedSequence() {
	}

	static IFile of(ExecutionEvent event) throws CommandProblem {
		ISelection selection = HandlerUtil.getCurrentSelection(event);
		IFile file = null;
		if (selection instanceof IStructuredSelection structured && !structured.isEmpty()) {
			file = Adapters.adapt(structured.getFirstElement(), IFile.class);
		}
		IEditorPart editor = HandlerUtil.getActiveEditor(event);
		if (file == null && editor != null && editor.getEditorInput() instanceof IFileEditorInput input) {
			file = input.getFile();
		}
		if (file == null) {
			throw new CommandProblem("Select a .lanes file, or open one in an editor.");
		}
		return file;
	}
}
