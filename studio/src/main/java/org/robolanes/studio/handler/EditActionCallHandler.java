package org.robolanes.studio.handler;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.eclipse.emf.common.command.Command;
import org.robolanes.Action;
import org.robolanes.Argument;
import org.robolanes.Expression;
import org.robolanes.Parameter;
import org.robolanes.RobolanesFactory;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.edit.Values;
import org.robolanes.studio.handler.ActionFormActions.EditActionCallOperation;

/**
 * Applies the call form: each parameter gets the variable the user picked or the literal typed (of
 * the parameter's own type), and the result goes to the chosen variable or nowhere. Input that does
 * not fit is refused, changing nothing.
 */
public class EditActionCallHandler extends SequenceEditHandler<EditActionCallOperation> {

	@Override
	public Optional<Command> createCommand(EditActionCallOperation operation) {
		Optional<Action> found = state.action(operation.getActionId());
		if (found.isEmpty() || found.get().getDefinition() == null || found.get().getDefinition().eIsProxy()) {
			return doNothing();
		}
		Action action = found.get();
		Sequence sequence = state.document().sequence();
		Map<String, String> given = operation.getArguments();
		List<Argument> arguments = new ArrayList<>();
		for (Parameter parameter : action.getDefinition().getParameters()) {
			String text = given.get(parameter.getName());
			if (text == null) {
				continue;
			}
			Optional<Variable> variable = sequence.getVariables().stream().filter(v -> v.getName().equals(text.strip())).findFirst();
			Expression value = variable.isPresent() ? Values.reference(variable.get()) : Values.literal(parameter.getType(), text);
			if (value == null) {
				return doNothing();
			}
			Argument argument = RobolanesFactory.eINSTANCE.createArgument();
			argument.setParameter(parameter);
			argument.setValue(value);
			arguments.add(argument);
		}
		Optional<Variable> result = operation.getResult() == null || operation.getResult().isBlank() ? Optional.empty()
				: sequence.getVariables().stream().filter(v -> v.getName().equals(operation.getResult())).findFirst();
		if (operation.getResult() != null && !operation.getResult().isBlank() && result.isEmpty()) {
			return doNothing();
		}
		return edit("Edit " + action.getName(), model -> {
			for (Argument argument : arguments) {
				action.getArguments().stream().filter(a -> a.getParameter() == argument.getParameter()).findFirst()
						.ifPresentOrElse(existing -> existing.setValue(argument.getValue()), () -> action.getArguments().add(argument));
			}
			action.setResult(result.orElse(null));
		});
	}
}
