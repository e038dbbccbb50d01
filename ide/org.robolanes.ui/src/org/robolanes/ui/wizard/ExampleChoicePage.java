package org.robolanes.ui.wizard;

import java.util.List;

import org.eclipse.jface.wizard.WizardPage;
import org.eclipse.swt.SWT;
import org.eclipse.swt.layout.GridData;
import org.eclipse.swt.layout.GridLayout;
import org.eclipse.swt.widgets.Composite;
import org.eclipse.swt.widgets.Label;

/** Picks the example a new project starts from. */
final class ExampleChoicePage extends WizardPage {

	private final List<String> examples;
	private org.eclipse.swt.widgets.List choice;

	ExampleChoicePage(List<String> examples) {
		super("example");
		this.examples = examples;
		setTitle("Start from an example");
		setDescription("The project gets the example's robot class and sequences.");
	}

	@Override
	public void createControl(Composite parent) {
		Composite area = new Composite(parent, SWT.NONE);
		area.setLayout(new GridLayout(1, false));
		new Label(area, SWT.NONE).setText("&Example:");
		choice = new org.eclipse.swt.widgets.List(area, SWT.BORDER | SWT.SINGLE | SWT.V_SCROLL);
		examples.forEach(choice::add);
		choice.setLayoutData(new GridData(SWT.FILL, SWT.FILL, true, true));
		if (!examples.isEmpty()) {
			choice.select(0);
		}
		setControl(area);
	}

	/** The chosen example's name. */
	String example() {
		return examples.get(Math.max(0, choice.getSelectionIndex()));
	}
}
