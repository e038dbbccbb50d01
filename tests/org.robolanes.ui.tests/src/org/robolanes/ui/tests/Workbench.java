package org.robolanes.ui.tests;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.Predicate;

import org.eclipse.core.resources.ResourcesPlugin;
import org.eclipse.core.runtime.jobs.Job;
import org.eclipse.swt.SWT;
import org.eclipse.swt.graphics.GC;
import org.eclipse.swt.graphics.Image;
import org.eclipse.swt.graphics.ImageData;
import org.eclipse.swt.graphics.ImageLoader;
import org.eclipse.swt.graphics.Rectangle;
import org.eclipse.swt.widgets.Button;
import org.eclipse.swt.widgets.Composite;
import org.eclipse.swt.widgets.Control;
import org.eclipse.swt.widgets.Display;
import org.eclipse.swt.widgets.Event;
import org.eclipse.swt.widgets.Shell;
import org.eclipse.ui.IWorkbenchPage;
import org.eclipse.ui.PlatformUI;

/** Driving the workbench from tests that run in its UI thread: waiting, finding widgets, answering dialogs. */
final class Workbench {

	private static final Duration TIMEOUT = Duration.ofSeconds(30);

	private Workbench() {
	}

	static Display display() {
		return PlatformUI.getWorkbench().getDisplay();
	}

	static IWorkbenchPage page() {
		return PlatformUI.getWorkbench().getActiveWorkbenchWindow().getActivePage();
	}

	/** Runs the event loop until the condition holds; fails the test after 30 s. */
	static void waitUntil(String what, BooleanSupplier condition) {
		long deadline = System.nanoTime() + TIMEOUT.toNanos();
		while (!condition.getAsBoolean()) {
			if (System.nanoTime() > deadline) {
				fail("Waited 30 s for " + what);
			}
			if (!display().readAndDispatch()) {
				display().timerExec(20, () -> {
				});
				display().sleep();
			}
		}
	}

	/** Lets the auto-build (the RoboLanes builder) finish, and the UI catch up with it. */
	static void waitForBuild() {
		try {
			Job.getJobManager().wakeUp(ResourcesPlugin.FAMILY_AUTO_BUILD);
			Job.getJobManager().join(ResourcesPlugin.FAMILY_AUTO_BUILD, null);
		} catch (InterruptedException e) {
			Thread.currentThread().interrupt();
			fail("Interrupted while waiting for the build");
		}
		drainEvents(); // what the build left for the UI
	}

	/**
	 * Handles the events already queued, for a few seconds at most: a view that keeps posting events
	 * (the Problems view on a slow machine) must neither stall a test nor fail it over a picture.
	 */
	static void drainEvents() {
		long deadline = System.nanoTime() + Duration.ofSeconds(3).toNanos();
		while (display().readAndDispatch() && System.nanoTime() < deadline) {
			// handled
		}
	}

	/** Answers the first dialog that opens and matches, from inside its modal event loop. */
	static void whenShellOpens(Predicate<Shell> matches, Consumer<Shell> answer) {
		display().timerExec(100, new Runnable() {
			@Override
			public void run() {
				for (Shell shell : display().getShells()) {
					if (!shell.isDisposed() && shell.isVisible() && matches.test(shell)) {
						answer.accept(shell);
						return;
					}
				}
				display().timerExec(100, this);
			}
		});
	}

	static Predicate<Shell> titled(String title) {
		return shell -> title.equals(shell.getText());
	}

	/** Every control of the type under the root, depth first. */
	static <T extends Control> List<T> controls(Composite root, Class<T> type) {
		List<T> found = new ArrayList<>();
		for (Control child : root.getChildren()) {
			if (type.isInstance(child)) {
				found.add(type.cast(child));
			}
			if (child instanceof Composite composite) {
				found.addAll(controls(composite, type));
			}
		}
		return found;
	}

	/** Presses the button with this label (mnemonics ignored), as a click would. */
	static void press(Shell shell, String label) {
		Button button = controls(shell, Button.class).stream().filter(each -> each.getText().replace("&", "").equals(label)).findFirst()
				.orElseThrow(() -> new AssertionError("No button '" + label + "' in " + shell.getText()));
		button.notifyListeners(SWT.Selection, new Event());
	}

	/** Saves a picture of the workbench window to the screenshot folder (kept as a test artifact). */
	static Path screenshot(String name) throws IOException {
		Shell shell = PlatformUI.getWorkbench().getActiveWorkbenchWindow().getShell();
		drainEvents(); // let the window paint what is pending
		Rectangle bounds = shell.getBounds();
		Image image = new Image(display(), bounds.width, bounds.height);
		GC gc = new GC(display());
		try {
			gc.copyArea(image, bounds.x, bounds.y);
			Path folder = Path.of(System.getProperty("robolanes.screenshots", "target/screenshots"));
			Files.createDirectories(folder);
			Path file = folder.resolve(name + ".png");
			ImageLoader loader = new ImageLoader();
			loader.data = new ImageData[] { image.getImageData() };
			loader.save(file.toString(), SWT.IMAGE_PNG);
			return file;
		} finally {
			gc.dispose();
			image.dispose();
		}
	}
}
