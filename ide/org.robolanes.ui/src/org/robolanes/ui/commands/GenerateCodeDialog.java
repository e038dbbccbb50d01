package org.robolanes.ui.commands;

import java.util.List;

import org.eclipse.core.resources.IFile;
import org.eclipse.core.resources.IFolder;
import org.eclipse.core.runtime.IPath;
import org.eclipse.jface.dialogs.IDialogConstants;
import org.eclipse.jface.dialogs.TitleAreaDialog;
import org.eclipse.swt.SWT;
import org.eclipse.swt.layout.GridData;
import org.eclipse.swt.layout.GridLayout;
import org.eclipse.swt.widgets.Combo;
import org.eclipse.swt.widgets.Composite;
import org.eclipse.swt.widgets.Control;
import org.eclipse.swt.widgets.Label;
import org.eclipse.swt.widgets.Shell;
import org.eclipse.swt.widgets.Text;
import org.robolanes.generator.Target;

/** Asks for the target and the output folder (inside the sequence's project) of "Generate code…". */
final class GenerateCodeDialog extends TitleAreaDialog {

	private final IFile sequence;
	private final List<Target> targets;
	private Combo targetChoice;
	private Text folderField;
	private Target target;
	private IFolder outputFolder;

	GenerateCodeDialog(Shell shell, IFile sequence, List<Target> targets) {
		super(shell);
		this.sequence = sequence;
		this.targets = targets;
	}

	@Override
	protected void configureShell(Shell shell) {
		super.configureShell(shell);
		shell.setText(GenerateCodeHandler.TITLE);
	}

	@Override
	protected Control createDialogArea(Composite parent) {
		setTitle("Generate code for " + sequence.getName());
		setMessage("Pick a target; the files go to a folder of project " + sequence.getProject().getName() + ".");
		Composite area = (Composite) super.createDialogArea(parent);
		Composite fields = new Composite(area, SWT.NONE);
		fields.setLayout(new GridLayout(2, false));
		fields.setLayoutData(new GridData(SWT.FILL, SWT.FILL, true, true));
		new Label(fields, SWT.NONE).setText("&Target:");
		targetChoice = new Combo(fields, SWT.READ_ONLY);
		targets.forEach(each -> targetChoice.add(each.name() + " - " + each.description()));
		targetChoice.select(0);
		targetChoice.setLayoutData(new GridData(SWT.FILL, SWT.CENTER, true, false));
		new Label(fields, SWT.NONE).setText("&Output folder:");
		folderField = new Text(fields, SWT.BORDER);
		folderField.setLayoutData(new GridData(SWT.FILL, SWT.CENTER, true, false));
		targetChoice.addModifyListener(event -> suggestFolder());
		folderField.addModifyListener(event -> check());
		suggestFolder();
		return area;
	}

	/** generated/NAME-TARGET, like the README's examples. */
	private void suggestFolder() {
		String name = sequence.getFullPath().removeFileExtension().lastSegment();
		folderField.setText("generated/" + name + "-" + targets.get(targetChoice.getSelectionIndex()).name());
	}

	private void check() {
		String folder = folderField.getText().strip();
		IPath path = IPath.fromPortableString(folder);
		String problem = folder.isEmpty() ? "Name the output folder."
				: path.isAbsolute() || folder.contains("..") ? "The output folder is a path inside the project, such as generated/out." : null;
		setErrorMessage(problem);
		if (getButton(IDialogConstants.OK_ID) != null) {
			getButton(IDialogConstants.OK_ID).setEnabled(problem == null);
		}
	}

	@Override
	protected void createButtonsForButtonBar(Composite parent) {
		createButton(parent, IDialogConstants.OK_ID, "&Generate", true);
		createButton(parent, IDialogConstants.CANCEL_ID, IDialogConstants.CANCEL_LABEL, false);
	}

	@Override
	protected void okPressed() {
		target = targets.get(targetChoice.getSelectionIndex());
		outputFolder = sequence.getProject().getFolder(IPath.fromPortableString(folderField.getText().strip()));
		super.okPressed();
	}

	Target target() {
		return target;
	}

	IFolder outputFolder() {
		return outputFolder;
	}
}
