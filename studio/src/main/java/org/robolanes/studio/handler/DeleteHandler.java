package org.robolanes.studio.handler;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.eclipse.emf.common.command.Command;
import org.eclipse.glsp.server.operations.DeleteOperation;
import org.robolanes.Action;

/** Deletes actions (and every dependency on them) and dependencies; lanes and variables stay. */
public class DeleteHandler extends SequenceEditHandler<DeleteOperation> {

	@Override
	public Optional<Command> createCommand(DeleteOperation operation) {
		List<Action> actions = new ArrayList<>();
		List<Action[]> dependencies = new ArrayList<>();
		for (String id : operation.getElementIds()) {
			state.action(id).ifPresent(actions::add);
			state.dependency(id).ifPresent(dependencies::add);
		}
		if (actions.isEmpty() && dependencies.isEmpty()) {
			return doNothing();
		}
		return edit("Delete", model -> {
			for (Action[] dependency : dependencies) {
				dependency[1].getAfter().remove(dependency[0]);
			}
			for (Action action : actions) {
				model.getActions().forEach(other -> other.getAfter().remove(action));
				model.getActions().remove(action);
			}
		});
	}
}
