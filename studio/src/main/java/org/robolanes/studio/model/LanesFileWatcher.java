package org.robolanes.studio.model;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;

import org.eclipse.glsp.server.actions.AbstractActionHandler;
import org.eclipse.glsp.server.actions.Action;
import org.eclipse.glsp.server.actions.ActionDispatcher;
import org.eclipse.glsp.server.actions.MessageAction;
import org.eclipse.glsp.server.features.core.model.ModelSubmissionHandler;
import org.eclipse.glsp.server.features.sourcemodelwatcher.SourceModelWatcher;
import org.eclipse.glsp.server.types.Severity;

import com.google.inject.Inject;

/**
 * Notices when the open file changes on disk (another editor, a version-control checkout) by looking
 * twice a second, and hands that to the dispatcher thread: a diagram without unsaved edits reloads;
 * one with unsaved edits says so and keeps them (saving then keeps the disk version beside the file).
 * A robot class the sequence uses that changes (a domain expert's edit) is loaded again, whatever the
 * edits: the text stays as it is, and the diagram, palette and markers follow the new robot class.
 */
public class LanesFileWatcher implements SourceModelWatcher {

	/** Internal: the file changed on disk. */
	public static final class DiskChangedAction extends Action {
		public static final String KIND = "robolanesDiskChanged";

		public DiskChangedAction() {
			super(KIND);
		}
	}

	/** To the client: a robot class changed on disk, so its palette, which lists what it offers, is out of date. */
	public static final class RobotClassesChangedAction extends Action {
		public static final String KIND = "robolanesRobotClassesChanged";

		public RobotClassesChangedAction() {
			super(KIND);
		}
	}

	@Inject
	private LanesModelState state;

	@Inject
	private ActionDispatcher dispatcher;

	private ScheduledExecutorService poller;
	private volatile boolean paused;
	private String reported;

	@Override
	public synchronized void startWatching() {
		if (poller == null) {
			poller = Executors.newSingleThreadScheduledExecutor(runnable -> {
				Thread thread = new Thread(runnable, "robolanes-file-watcher");
				thread.setDaemon(true);
				return thread;
			});
			poller.scheduleWithFixedDelay(this::poll, 500, 500, TimeUnit.MILLISECONDS);
		}
	}

	private void poll() {
		try {
			LanesDocument document = state.document();
			if (paused || document == null) {
				return;
			}
			boolean textChanged = false;
			if (document.changedOnDisk()) {
				String disk = document.diskText();
				textChanged = !disk.equals(reported);
				reported = disk;
			}
			if (textChanged || !document.robotClassesChangedOnDisk().isEmpty()) {
				dispatcher.dispatch(new DiskChangedAction());
			}
		} catch (IOException unreadable) {
			// The file is being replaced (or was deleted); look again next time.
		}
	}

	@Override
	public synchronized void stopWatching() {
		if (poller != null) {
			poller.shutdownNow();
			poller = null;
		}
	}

	@Override
	public void pauseWatching() {
		paused = true;
	}

	@Override
	public void continueWatching() {
		paused = false;
	}

	/** Reloads, or warns, on the dispatcher thread where the model may be changed. */
	public static class DiskChangedHandler extends AbstractActionHandler<DiskChangedAction> {

		@Inject
		private LanesModelState state;

		@Inject
		private ModelSubmissionHandler submission;

		@Override
		protected List<Action> executeAction(DiskChangedAction action) {
			LanesDocument document = state.document();
			try {
				if (!document.changedOnDisk()) {
					return reloadRobotClasses(document);
				}
				String name = document.file().getFileName().toString();
				if (document.isDirty()) {
					return List.of(new MessageAction(Severity.WARNING, name + " changed on disk. Your unsaved edits are kept here; when you save,"
							+ " the version on disk is kept beside it as " + name + ".on-disk-<time>."));
				}
				String disk = document.diskText();
				document.setText(disk);
				document.markSaved(disk);
				state.forgetHistory();
				List<Action> actions = new ArrayList<>(submission.submitModel());
				actions.add(new MessageAction(Severity.INFO, name + " changed on disk and was reloaded."));
				return actions;
			} catch (IOException unreadable) {
				return List.of(new MessageAction(Severity.WARNING, "Cannot read " + document.file() + " again: " + unreadable.getMessage()));
			}
		}

		private List<Action> reloadRobotClasses(LanesDocument document) {
			List<Path> changed = document.robotClassesChangedOnDisk();
			if (changed.isEmpty()) {
				return List.of();
			}
			document.reloadRobotClasses();
			List<Action> actions = new ArrayList<>(submission.submitModel());
			actions.add(new RobotClassesChangedAction());
			String names = changed.stream().map(path -> path.getFileName().toString()).collect(Collectors.joining(", "));
			actions.add(new MessageAction(Severity.INFO, names + " changed on disk: the diagram now uses the robot classes as they are."));
			return actions;
		}
	}
}
