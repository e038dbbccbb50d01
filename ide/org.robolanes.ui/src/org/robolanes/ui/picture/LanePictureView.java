package org.robolanes.ui.picture;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;

import org.eclipse.swt.SWT;
import org.eclipse.swt.SWTException;
import org.eclipse.swt.custom.ScrolledComposite;
import org.eclipse.swt.graphics.Image;
import org.eclipse.swt.widgets.Composite;
import org.eclipse.swt.widgets.Label;
import org.eclipse.ui.part.ViewPart;

/**
 * Shows a sequence's lane picture: the SVG of {@code robolanes render}, drawn by SWT's SVG support
 * (the org.eclipse.swt.svg fragment), scrollable when larger than the view.
 */
public class LanePictureView extends ViewPart {

	public static final String ID = "org.robolanes.ui.lanePicture";

	private ScrolledComposite scroller;
	private Label picture;
	private Image image;
	private String svg;

	@Override
	public void createPartControl(Composite parent) {
		scroller = new ScrolledComposite(parent, SWT.H_SCROLL | SWT.V_SCROLL);
		picture = new Label(scroller, SWT.NONE);
		picture.setBackground(parent.getDisplay().getSystemColor(SWT.COLOR_WHITE));
		picture.setText("Open a .lanes file and run RoboLanes > Open lane picture.");
		scroller.setContent(picture);
		picture.setSize(picture.computeSize(SWT.DEFAULT, SWT.DEFAULT));
	}

	/** Shows the picture of the sequence in {@code source}. */
	public void show(String source, String svg) {
		this.svg = svg;
		setContentDescription(source);
		Image previous = image;
		try {
			image = new Image(picture.getDisplay(), new ByteArrayInputStream(svg.getBytes(StandardCharsets.UTF_8)));
			picture.setImage(image);
		} catch (SWTException unsupported) {
			image = null;
			picture.setText("This Eclipse cannot draw SVG (" + unsupported.getMessage() + "); use 'robolanes render' instead.");
		}
		if (previous != null) {
			previous.dispose();
		}
		picture.setSize(picture.computeSize(SWT.DEFAULT, SWT.DEFAULT));
	}

	/** The SVG shown, null before the first picture. */
	public String svg() {
		return svg;
	}

	/** The picture as drawn, null before the first picture or when SVG cannot be drawn. */
	public Image image() {
		return image;
	}

	@Override
	public void setFocus() {
		scroller.setFocus();
	}

	@Override
	public void dispose() {
		if (image != null) {
			image.dispose();
		}
		super.dispose();
	}
}
