package org.robolanes.studio.model;

import java.util.List;

import org.eclipse.glsp.graph.GModelElement;
import org.eclipse.glsp.server.actions.Action;

/**
 * Tells the client to change its diagram by a {@link DiagramPatch} instead of replacing all of it
 * (the studio's own action; its client counterpart is {@code PatchModelCommand}).
 */
public class PatchModelAction extends Action {

	public static final String KIND = "patchModel";

	private final List<String> removed;
	private final List<GModelElement> changed;
	private final List<DiagramPatch.Addition> added;

	public PatchModelAction(DiagramPatch patch) {
		super(KIND);
		this.removed = patch.removed();
		this.changed = patch.changed();
		this.added = patch.added();
	}

	public List<String> getRemoved() {
		return removed;
	}

	public List<GModelElement> getChanged() {
		return changed;
	}

	public List<DiagramPatch.Addition> getAdded() {
		return added;
	}
}
