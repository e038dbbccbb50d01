package org.robolanes.studio.model;

import java.util.HashMap;
import java.util.Map;
import java.util.Optional;

import org.eclipse.glsp.graph.GModelIndex;
import org.eclipse.glsp.graph.GModelRoot;
import org.eclipse.glsp.server.model.DefaultGModelState;
import org.robolanes.Action;

/**
 * The state of one open diagram: the document it shows, and the actions and dependencies behind its
 * element ids.
 */
public class LanesModelState extends DefaultGModelState {

	private LanesDocument document;
	private final Map<String, Action> actionsById = new HashMap<>();
	private final Map<String, Action[]> dependenciesById = new HashMap<>();

	/**
	 * The element index is made when first asked for (by an operation, or the markers after an
	 * update), not for every new diagram: GLSP's index adapts every element, which at a thousand
	 * actions was a sizeable part of the time before the new diagram could go to the client.
	 */
	@Override
	public void updateRoot(GModelRoot newRoot) {
		setRoot(newRoot);
		index = null;
	}

	@Override
	public GModelIndex getIndex() {
		if (index == null && currentModel != null) {
			index = getOrUpdateIndex(currentModel);
		}
		return index;
	}

	public LanesDocument document() {
		return document;
	}

	public void setDocument(LanesDocument document) {
		this.document = document;
	}

	void indexAction(String id, Action action) {
		actionsById.put(id, action);
	}

	void indexDependency(String id, Action from, Action to) {
		dependenciesById.put(id, new Action[] { from, to });
	}

	void clearIndex() {
		actionsById.clear();
		dependenciesById.clear();
	}

	/** The predecessor and successor a dependency element of the current diagram stands for. */
	public Optional<Action[]> dependency(String elementId) {
		return Optional.ofNullable(dependenciesById.get(elementId));
	}

	/** The action an element id of the current diagram stands for. */
	public Optional<Action> action(String elementId) {
		return Optional.ofNullable(actionsById.get(elementId));
	}

	/** After a reload from disk, undo must not step back into the replaced text. */
	void forgetHistory() {
		commandStack.flush();
	}
}
