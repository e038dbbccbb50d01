package org.robolanes.robotclass.formatting2;

import org.eclipse.xtext.formatting2.IFormattableDocument;
import org.eclipse.xtext.formatting2.regionaccess.ISemanticRegionsFinder;
import org.robolanes.RobolanesPackage.Literals;

/** How both languages lay out a duration: {@code 0.5 .. 3 s}. */
public final class DurationLayout {

	private DurationLayout() {
	}

	public static void apply(ISemanticRegionsFinder duration, IFormattableDocument doc) {
		doc.surround(duration.keyword(".."), space -> space.oneSpace());
		doc.prepend(duration.feature(Literals.DURATION__UNIT), space -> space.oneSpace());
	}
}
