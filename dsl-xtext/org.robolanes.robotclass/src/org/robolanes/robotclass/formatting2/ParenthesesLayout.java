package org.robolanes.robotclass.formatting2;

import org.eclipse.xtext.formatting2.IFormattableDocument;
import org.eclipse.xtext.formatting2.regionaccess.ISemanticRegion;
import org.eclipse.xtext.formatting2.regionaccess.ISemanticRegionsFinder;

/** How both languages lay out a parenthesised list, a definition's parameters or a call's arguments: {@code (a, b)}. */
public final class ParenthesesLayout {

	private ParenthesesLayout() {
	}

	public static void apply(ISemanticRegionsFinder regions, IFormattableDocument doc) {
		doc.prepend(regions.keyword("("), space -> space.noSpace());
		doc.append(regions.keyword("("), space -> space.noSpace());
		doc.prepend(regions.keyword(")"), space -> space.noSpace());
		for (ISemanticRegion comma : regions.keywords(",")) {
			doc.prepend(comma, space -> space.noSpace());
			doc.append(comma, space -> space.oneSpace());
		}
	}
}
