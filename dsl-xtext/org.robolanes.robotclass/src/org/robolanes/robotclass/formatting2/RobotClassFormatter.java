package org.robolanes.robotclass.formatting2;

import org.eclipse.xtext.formatting2.AbstractJavaFormatter;
import org.eclipse.xtext.formatting2.IFormattableDocument;
import org.robolanes.ActionDefinition;
import org.robolanes.Duration;
import org.robolanes.ResourceComponent;
import org.robolanes.RobotClass;
import org.robolanes.StructType;

/** Lays out robot classes as in the shipped examples: one member per line, four-space blocks. */
public class RobotClassFormatter extends AbstractJavaFormatter {

	protected void format(RobotClass robotClass, IFormattableDocument doc) {
		robotClass.getTypes().forEach(doc::format);
		robotClass.getResources().forEach(doc::format);
	}

	protected void format(StructType struct, IFormattableDocument doc) {
		struct.getFields().forEach(field -> doc.append(field, line -> line.newLine()));
	}

	protected void format(ResourceComponent resource, IFormattableDocument doc) {
		resource.getActions().forEach(doc::format);
	}

	protected void format(ActionDefinition action, IFormattableDocument doc) {
		doc.append(action, line -> line.newLine());
		doc.surround(regionFor(action).keyword("duration"), space -> space.oneSpace());
		doc.format(action.getDuration());
	}

	protected void format(Duration duration, IFormattableDocument doc) {
		DurationLayout.apply(regionFor(duration), doc);
	}
}
