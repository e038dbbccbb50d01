package org.robolanes.ui.builder;

import java.util.Arrays;

import org.eclipse.core.commands.AbstractHandler;
import org.eclipse.core.commands.ExecutionEvent;
import org.eclipse.core.resources.IProject;
import org.eclipse.core.resources.IProjectDescription;
import org.eclipse.core.resources.IResource;
import org.eclipse.core.runtime.Adapters;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.jface.dialogs.MessageDialog;
import org.eclipse.jface.viewers.IStructuredSelection;
import org.eclipse.ui.handlers.HandlerUtil;

/**
 * "Configure > Validate RoboLanes files": gives an existing project (one imported, not made by the
 * wizard) the RoboLanes nature, so its builder validates the project's files from now on.
 */
public class AddNatureHandler extends AbstractHandler {

	@Override
	public Object execute(ExecutionEvent event) {
		if (!(HandlerUtil.getCurrentSelection(event) instanceof IStructuredSelection selection)) {
			return null;
		}
		for (Object element : selection) {
			IResource resource = Adapters.adapt(element, IResource.class);
			if (resource != null) {
				try {
					addNature(resource.getProject());
				} catch (CoreException failed) {
					MessageDialog.openError(HandlerUtil.getActiveShell(event), "Validate RoboLanes files",
							resource.getProject().getName() + " could not be configured: " + failed.getStatus().getMessage());
				}
			}
		}
		return null;
	}

	/** Adds the nature (whose builder then runs a full build); nothing if the project has it already. */
	public static void addNature(IProject project) throws CoreException {
		if (project.hasNature(RoboLanesNature.ID)) {
			return;
		}
		IProjectDescription description = project.getDescription();
		String[] natures = Arrays.copyOf(description.getNatureIds(), description.getNatureIds().length + 1);
		natures[natures.length - 1] = RoboLanesNature.ID;
		description.setNatureIds(natures);
		project.setDescription(description, null);
	}
}
