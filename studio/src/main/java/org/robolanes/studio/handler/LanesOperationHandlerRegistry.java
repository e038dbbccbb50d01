package org.robolanes.studio.handler;

import java.util.Optional;
import java.util.Set;

import org.eclipse.glsp.server.internal.operations.DefaultOperationHandlerRegistry;
import org.eclipse.glsp.server.operations.CreateOperation;
import org.eclipse.glsp.server.operations.Operation;
import org.eclipse.glsp.server.operations.OperationHandler;
import org.robolanes.studio.utils.LanesModelTypes;

import com.google.inject.Inject;

/**
 * Finds the handler of an operation. GLSP registers a create handler under each element type it
 * lists, but the palette's types name one action definition each ({@code node:action:Base.MoveTo}),
 * and only the open sequence's robot class knows them: all of them go to the one handler of
 * {@code node:action}, which checks the definition and the lane itself.
 */
public class LanesOperationHandlerRegistry extends DefaultOperationHandlerRegistry {

	@Inject
	public LanesOperationHandlerRegistry(Set<OperationHandler<?>> handlers) {
		super(handlers);
	}

	@Override
	protected String deriveKey(Operation key, String elementTypeId) {
		boolean actionOfDefinition = elementTypeId != null && elementTypeId.startsWith(LanesModelTypes.ACTION + ":");
		return super.deriveKey(key, actionOfDefinition ? LanesModelTypes.ACTION : elementTypeId);
	}

	@Override
	public Optional<OperationHandler<?>> getOperationHandler(Operation operation) {
		Optional<OperationHandler<?>> handler = get(operation);
		return operation instanceof CreateOperation ? handler.filter(candidate -> candidate.handles(operation)) : handler;
	}
}
