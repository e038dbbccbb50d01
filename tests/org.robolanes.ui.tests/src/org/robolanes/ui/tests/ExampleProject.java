package org.robolanes.ui.tests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.robolanes.ui.tests.Workbench.controls;
import static org.robolanes.ui.tests.Workbench.press;
import static org.robolanes.ui.tests.Workbench.titled;
import static org.robolanes.ui.tests.Workbench.waitForBuild;
import static org.robolanes.ui.tests.Workbench.waitUntil;
import static org.robolanes.ui.tests.Workbench.whenShellOpens;

import java.util.Arrays;

import org.eclipse.core.resources.IProject;
import org.eclipse.core.resources.ResourcesPlugin;
import org.eclipse.jface.viewers.StructuredSelection;
import org.eclipse.jface.wizard.WizardDialog;
import org.eclipse.swt.widgets.Label;
import org.eclipse.swt.widgets.List;
import org.eclipse.swt.widgets.Shell;
import org.eclipse.swt.widgets.Text;
import org.eclipse.ui.PlatformUI;
import org.robolanes.ui.wizard.NewRoboLanesProjectWizard;

/** The vacuum-cleaner example as a workspace project, made once with the "New RoboLanes project" wizard. */
final class ExampleProject {

	static final String NAME = "vacuum";

	private ExampleProject() {
	}

	static IProject vacuum() {
		IProject project = ResourcesPlugin.getWorkspace().getRoot().getProject(NAME);
		if (!project.exists()) {
			createWithWizard(NAME, "vacuum");
		}
		assertTrue(project.isOpen(), "the wizard made and opened project " + NAME);
		waitForBuild();
		return project;
	}

	/** Fills in the wizard as a user would: the name on the first page, the example on the second, Finish. */
	static void createWithWizard(String projectName, String example) {
		NewRoboLanesProjectWizard wizard = new NewRoboLanesProjectWizard();
		wizard.init(PlatformUI.getWorkbench(), StructuredSelection.EMPTY);
		WizardDialog dialog = new WizardDialog(PlatformUI.getWorkbench().getActiveWorkbenchWindow().getShell(), wizard);
		dialog.setBlockOnOpen(false);
		dialog.open();
		Shell shell = dialog.getShell();
		controls(shell, Text.class).get(0).setText(projectName);
		press(shell, "Next >");
		List examples = controls(shell, List.class).get(0);
		int index = Arrays.asList(examples.getItems()).indexOf(example);
		assertTrue(index >= 0, "the wizard offers example " + example + ", offered: " + Arrays.toString(examples.getItems()));
		examples.setSelection(index);
		StringBuilder error = new StringBuilder();
		whenShellOpens(titled(wizard.getWindowTitle()).and(other -> other != shell), message -> {
			controls(message, Label.class).forEach(label -> error.append(label.getText()));
			message.close();
		});
		press(shell, "Finish");
		waitUntil("the wizard to close", () -> shell.isDisposed() || !error.isEmpty());
		assertEquals("", error.toString(), "the wizard reported no error");
	}
}
