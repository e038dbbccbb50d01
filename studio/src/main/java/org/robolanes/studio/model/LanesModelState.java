package org.robolanes.studio.model;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.eclipse.glsp.graph.GModelIndex;
import org.eclipse.glsp.graph.GModelRoot;
import org.eclipse.glsp.server.model.DefaultGModelState;
import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.studio.utils.LanesModelTypes;

/**
 * The state of one open diagram: the document it shows, and the actions and dependencies behind its
 * element ids (named as {@link LanesModelTypes} names them).
 */
public class LanesModelState extends DefaultGModelState {

	private LanesDocument document;
	private Elements elements;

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

	/** The predecessor and successor a dependency element of the current diagram stands for. */
	public Optional<Action[]> dependency(String elementId) {
		return Optional.ofNullable(elements().dependencies().get(elementId));
	}

	/** The action an element id of the current diagram stands for. */
	public Optional<Action> action(String elementId) {
		return Optional.ofNullable(elements().actions().get(elementId));
	}

	/** The model's actions and dependencies by the ids of their diagram elements. */
	private record Elements(int version, Map<String, Action> actions, Map<String, Action[]> dependencies) {
	}

	/** The elements of the parsed model (an operation must not act on elements a parse has replaced). */
	private Elements elements() {
		Sequence sequence = document.sequence();
		if (elements == null || elements.version() != document.version()) {
			Map<String, Action> actions = new HashMap<>();
			Map<String, Action[]> dependencies = new HashMap<>();
			for (Action action : sequence == null ? List.<Action>of() : sequence.getActions()) {
				actions.put(LanesModelTypes.actionId(action.getName()), action);
				for (Action predecessor : action.getAfter()) {
					dependencies.put(LanesModelTypes.dependencyId(predecessor.getName(), action.getName()), new Action[] { predecessor, action });
				}
			}
			elements = new Elements(document.version(), actions, dependencies);
		}
		return elements;
	}

	/** After a reload from disk, undo must not step back into the replaced text. */
	void forgetHistory() {
		commandStack.flush();
	}
}
