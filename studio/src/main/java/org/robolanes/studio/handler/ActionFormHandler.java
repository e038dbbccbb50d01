package org.robolanes.studio.handler;

import java.util.List;
import java.util.Optional;

import org.eclipse.glsp.server.actions.AbstractActionHandler;
import org.eclipse.glsp.server.actions.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Argument;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.edit.Labels;
import org.robolanes.analysis.Types;
import org.robolanes.edit.Values;
import org.robolanes.studio.handler.ActionFormActions.Parameter;
import org.robolanes.studio.handler.ActionFormActions.RequestActionFormAction;
import org.robolanes.studio.handler.ActionFormActions.Result;
import org.robolanes.studio.handler.ActionFormActions.SetActionFormAction;
import org.robolanes.studio.model.LanesModelState;

import com.google.inject.Inject;

/** Answers the call form's request: the action's parameters with their type-correct variable choices. */
public class ActionFormHandler extends AbstractActionHandler<RequestActionFormAction> {

	@Inject
	private LanesModelState state;

	@Override
	protected List<Action> executeAction(RequestActionFormAction request) {
		Optional<org.robolanes.Action> found = state.action(request.getActionId());
		if (found.isEmpty() || found.get().getDefinition() == null || found.get().getDefinition().eIsProxy()) {
			return List.of();
		}
		org.robolanes.Action action = found.get();
		ActionDefinition definition = action.getDefinition();
		Sequence sequence = state.document().sequence();
		List<Parameter> parameters = definition.getParameters().stream().map(p -> {
			String value = action.getArguments().stream().filter(a -> a.getParameter() == p).map(Argument::getValue).findFirst()
					.map(Labels::expression).orElse("");
			return new Parameter(p.getName(), Types.nameOf(p.getType()), value, names(Values.choices(sequence, p.getType())),
					p.getType() instanceof org.robolanes.PrimitiveType);
		}).toList();
		Result result = new Result(definition.getReturnType() == null ? null : Types.nameOf(definition.getReturnType()),
				action.getResult() == null ? "" : action.getResult().getName(),
				definition.getReturnType() == null ? List.of()
						: names(sequence.getVariables().stream().filter(v -> Types.isAssignable(v.getType(), definition.getReturnType())).toList()));
		SetActionFormAction response = new SetActionFormAction(request.getActionId(),
				action.getName() + ": " + definition.getResource().getName() + "." + Labels.signature(definition), parameters, result);
		response.setResponseId(request.getRequestId());
		return List.of(response);
	}

	private static List<String> names(List<Variable> variables) {
		return variables.stream().map(Variable::getName).toList();
	}
}
