package org.robolanes.studio.model;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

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
 */
public class LanesFileWatcher implements SourceModelWatcher {

	/** Internal: the file changed on disk. */
	public static final class DiskChangedAction extends Action {
		public static final String KIND = "robolanesDiskChanged";

		public DiskChangedAction() {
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
			if (!paused && document != null && document.changedOnDisk()) {
				String disk = document.diskText();
				if (!disk.equals(reported)) {
					reported = disk;
					dispatcher.dispatch(new DiskChangedAction());
				}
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
					return List.of();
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
				List<Action> actions = new java.util.ArrayList<>(submission.submitModel());
				actions.add(new MessageAction(Severity.INFO, name + " changed on disk and was reloaded."));
				return actions;
			} catch (IOException unreadable) {
				return List.of(new MessageAction(Severity.WARNING, "Cannot read " + document.file() + " again: " + unreadable.getMessage()));
			}
		}
	}
}
