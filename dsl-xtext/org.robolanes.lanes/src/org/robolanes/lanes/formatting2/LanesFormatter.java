package org.robolanes.lanes.formatting2;

import org.eclipse.xtext.formatting2.AbstractJavaFormatter;
import org.eclipse.xtext.formatting2.IFormattableDocument;
import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.Variable;

/** Lays out sequences as in the shipped examples: one variable or action per line. */
public class LanesFormatter extends AbstractJavaFormatter {

	protected void format(Sequence sequence, IFormattableDocument doc) {
		sequence.getVariables().forEach(doc::format);
		sequence.getActions().forEach(doc::format);
	}

	protected void format(Variable variable, IFormattableDocument doc) {
		doc.append(variable, line -> line.newLine());
	}

	protected void format(Action action, IFormattableDocument doc) {
		doc.append(action, line -> line.newLine());
	}
}
