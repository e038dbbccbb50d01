package org.robolanes.studio.handler;

import java.util.List;
import java.util.Optional;

import org.eclipse.emf.common.command.Command;
import org.eclipse.glsp.server.operations.CreateEdgeOperation;
import org.eclipse.glsp.server.operations.CreateOperationHandler;
import org.eclipse.glsp.server.operations.Operation;
import org.robolanes.Action;
import org.robolanes.studio.utils.LanesModelTypes;

/** Draws a dependency from one action to another: the second now comes {@code after} the first. */
public class CreateDependencyHandler extends SequenceEditHandler<CreateEdgeOperation> implements CreateOperationHandler<CreateEdgeOperation> {

	@Override
	public List<String> getHandledElementTypeIds() {
		return List.of(LanesModelTypes.DEPENDENCY);
	}

	@Override
	public String getLabel() {
		return "after (dependency)";
	}

	@Override
	public boolean handles(Operation operation) {
		return operation instanceof CreateEdgeOperation create && LanesModelTypes.DEPENDENCY.equals(create.getElementTypeId());
	}

	@Override
	public Optional<Command> createCommand(CreateEdgeOperation operation) {
		Optional<Action> predecessor = state.action(operation.getSourceElementId());
		Optional<Action> successor = state.action(operation.getTargetElementId());
		if (predecessor.isEmpty() || successor.isEmpty() || predecessor.get() == successor.get()
				|| successor.get().getAfter().contains(predecessor.get())) {
			return doNothing();
		}
		return edit(successor.get().getName() + " after " + predecessor.get().getName(),
				model -> successor.get().getAfter().add(predecessor.get()));
	}
}
