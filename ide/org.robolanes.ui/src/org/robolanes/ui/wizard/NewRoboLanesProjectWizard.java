package org.robolanes.ui.wizard;

import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.net.URI;

import org.eclipse.core.resources.IProject;
import org.eclipse.core.resources.IProjectDescription;
import org.eclipse.core.resources.ResourcesPlugin;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.core.runtime.ILog;
import org.eclipse.core.runtime.IProgressMonitor;
import org.eclipse.core.runtime.SubMonitor;
import org.eclipse.jface.dialogs.MessageDialog;
import org.eclipse.jface.viewers.IStructuredSelection;
import org.eclipse.jface.wizard.Wizard;
import org.eclipse.ui.INewWizard;
import org.eclipse.ui.IWorkbench;
import org.eclipse.ui.actions.WorkspaceModifyOperation;
import org.eclipse.ui.dialogs.WizardNewProjectCreationPage;
import org.robolanes.ui.builder.RoboLanesNature;

/** "New RoboLanes project": a project with the RoboLanes nature (so its files are validated), filled with a chosen example. */
public class NewRoboLanesProjectWizard extends Wizard implements INewWizard {

	private WizardNewProjectCreationPage namePage;
	private ExampleChoicePage examplePage;

	@Override
	public void init(IWorkbench workbench, IStructuredSelection selection) {
		setWindowTitle("New RoboLanes Project");
		setNeedsProgressMonitor(true);
	}

	@Override
	public void addPages() {
		namePage = new WizardNewProjectCreationPage("name");
		namePage.setTitle("RoboLanes project");
		namePage.setDescription("A project for robot classes (.robotclass) and sequences (.lanes).");
		addPage(namePage);
		examplePage = new ExampleChoicePage(ExampleProjects.names());
		addPage(examplePage);
	}

	@Override
	public boolean performFinish() {
		// Read the pages here, in the UI thread: the operation runs in another one.
		IProject project = namePage.getProjectHandle();
		URI location = namePage.useDefaults() ? null : namePage.getLocationURI();
		String example = examplePage.example();
		try {
			getContainer().run(true, false, new WorkspaceModifyOperation() {
				@Override
				protected void execute(IProgressMonitor monitor) throws CoreException, InvocationTargetException {
					SubMonitor progress = SubMonitor.convert(monitor, "Creating " + project.getName(), 3);
					create(project, location, progress.split(1));
					try {
						ExampleProjects.copy(example, project, progress.split(2));
					} catch (IOException e) {
						throw new InvocationTargetException(e);
					}
				}
			});
			return true;
		} catch (InvocationTargetException failed) {
			ILog.of(getClass()).error("Creating project " + project.getName() + " failed", failed.getCause());
			MessageDialog.openError(getShell(), getWindowTitle(), "The project could not be created: " + failed.getCause().getMessage());
		} catch (InterruptedException cancelled) {
			Thread.currentThread().interrupt();
		}
		return false;
	}

	/** Creates and opens the project with the RoboLanes nature; a null location means the workspace. */
	private static void create(IProject project, URI location, IProgressMonitor monitor) throws CoreException {
		SubMonitor progress = SubMonitor.convert(monitor, 3);
		IProjectDescription description = ResourcesPlugin.getWorkspace().newProjectDescription(project.getName());
		description.setLocationURI(location);
		project.create(description, progress.split(1));
		project.open(progress.split(1));
		description = project.getDescription();
		description.setNatureIds(new String[] { RoboLanesNature.ID });
		project.setDescription(description, progress.split(1));
	}
}
