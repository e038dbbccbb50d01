package org.robolanes.ui.editor;

import org.eclipse.jface.text.IDocument;
import org.eclipse.jface.text.presentation.PresentationReconciler;

/** Syntax and semantic colouring of .robotclass and .lanes files in the generic editor. */
public class RoboLanesPresentationReconciler extends PresentationReconciler {

	public RoboLanesPresentationReconciler() {
		RoboLanesColouring colouring = new RoboLanesColouring();
		setDamager(colouring, IDocument.DEFAULT_CONTENT_TYPE);
		setRepairer(colouring, IDocument.DEFAULT_CONTENT_TYPE);
	}
}
