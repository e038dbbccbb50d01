package org.robolanes.studio.handler;

import java.util.Optional;

import org.eclipse.emf.common.command.Command;
import org.eclipse.glsp.server.features.directediting.ApplyLabelEditOperation;
import org.robolanes.Action;
import org.robolanes.edit.SequenceNames;

/** Renames an action by editing its name label; every {@code after} naming it follows. */
public class RenameActionHandler extends SequenceEditHandler<ApplyLabelEditOperation> {

	public static final String NAME_LABEL_SUFFIX = "_name";

	@Override
	public Optional<Command> createCommand(ApplyLabelEditOperation operation) {
		Optional<Action> action = actionOfLabel(operation.getLabelId());
		String name = operation.getText() == null ? "" : operation.getText().strip();
		if (action.isEmpty() || name.equals(action.get().getName())
				|| SequenceNames.problemWith(name, state.document().sequence()) != null) {
			return doNothing();
		}
		return edit("Rename " + action.get().getName() + " to " + name, model -> action.get().setName(name));
	}

	Optional<Action> actionOfLabel(String labelId) {
		if (labelId == null || !labelId.endsWith(NAME_LABEL_SUFFIX)) {
			return Optional.empty();
		}
		return state.action(labelId.substring(0, labelId.length() - NAME_LABEL_SUFFIX.length()));
	}
}
