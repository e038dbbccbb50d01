package org.robolanes.studio.model;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.glsp.graph.GModelRoot;
import org.eclipse.glsp.server.actions.Action;
import org.eclipse.glsp.server.features.core.model.ModelSubmissionHandler;
import org.eclipse.glsp.server.features.core.model.UpdateModelAction;
import org.eclipse.glsp.server.features.validation.MarkersReason;
import org.eclipse.glsp.server.features.validation.ModelValidator;
import org.eclipse.glsp.server.features.validation.RequestMarkersAction;

/**
 * Sends the client what changed rather than a whole new diagram when that is much smaller (a
 * {@link PatchModelAction}), and the live markers right after it, from the action thread.
 * <p>
 * GLSP would send all of a large diagram after every edit (a megabyte at a thousand actions, which
 * the browser then rebuilds), and validate on a timer thread: beside the next edit, which re-parses
 * the very resource being validated, and competing with the sending of the diagram the user waits for.
 */
public class LanesModelSubmissionHandler extends ModelSubmissionHandler {

	/** The diagram the client has. */
	private GModelRoot shown;

	@Override
	public List<Action> submitModelDirectly(String reason) {
		List<Action> actions = new ArrayList<>(super.submitModelDirectly(reason));
		GModelRoot next = modelState.getRoot();
		for (int i = 0; i < actions.size(); i++) {
			if (actions.get(i) instanceof UpdateModelAction && shown != null) {
				DiagramPatch patch = DiagramPatch.between(shown, next);
				if (patch.isWorthSending()) {
					actions.set(i, new PatchModelAction(patch));
				}
			}
		}
		shown = next;
		return actions;
	}

	@Override
	protected List<Action> validateModel(ModelValidator validator) {
		return List.of(new RequestMarkersAction(List.of(modelState.getRoot().getId()), MarkersReason.LIVE));
	}
}
