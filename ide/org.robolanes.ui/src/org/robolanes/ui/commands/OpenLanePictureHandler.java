package org.robolanes.ui.commands;

import org.eclipse.core.commands.AbstractHandler;
import org.eclipse.core.commands.ExecutionEvent;
import org.eclipse.jface.dialogs.MessageDialog;
import org.eclipse.ui.PartInitException;
import org.eclipse.ui.handlers.HandlerUtil;
import org.robolanes.render.LaneSvg;
import org.robolanes.ui.picture.LanePictureView;

/** "Open lane picture": the picture {@code robolanes render} draws, shown in the Lane Picture view. */
public class OpenLanePictureHandler extends AbstractHandler {

	private static final String TITLE = "Open lane picture";

	@Override
	public Object execute(ExecutionEvent event) {
		try {
			SequenceFile sequence = SequenceFile.read(SelectedSequence.of(event));
			LanePictureView view = (LanePictureView) HandlerUtil.getActiveWorkbenchWindow(event).getActivePage().showView(LanePictureView.ID);
			view.show(sequence.file().getFullPath().toString(), LaneSvg.render(sequence.sequence()));
		} catch (CommandProblem problem) {
			MessageDialog.openError(HandlerUtil.getActiveShell(event), TITLE, problem.getMessage());
		} catch (PartInitException e) {
			MessageDialog.openError(HandlerUtil.getActiveShell(event), TITLE, "The Lane Picture view cannot be opened: " + e.getMessage());
		}
		return null;
	}
}
