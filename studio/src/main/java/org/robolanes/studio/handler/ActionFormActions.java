package org.robolanes.studio.handler;

import java.util.List;
import java.util.Map;

import org.eclipse.glsp.server.actions.RequestAction;
import org.eclipse.glsp.server.actions.ResponseAction;
import org.eclipse.glsp.server.operations.Operation;

/**
 * The messages of the call form, which edits one action's arguments and result binding (the
 * client's action-form.ts sends and reads the same JSON).
 */
public final class ActionFormActions {

	private ActionFormActions() {
	}

	/** Asks for what the form shows for one action. */
	public static class RequestActionFormAction extends RequestAction<SetActionFormAction> {
		public static final String KIND = "requestActionForm";
		private String actionId;

		public RequestActionFormAction() {
			super(KIND);
		}

		public String getActionId() {
			return actionId;
		}
	}

	/** One parameter in the form: its type, current value, and the variables that fit it. */
	public record Parameter(String name, String type, String value, List<String> choices, boolean literalAllowed) {
	}

	/** The result binding: the definition's return type (null: none), the variable now bound, those that fit. */
	public record Result(String type, String variable, List<String> choices) {
	}

	public static class SetActionFormAction extends ResponseAction {
		public static final String KIND = "setActionForm";
		private String actionId;
		private String title;
		private List<Parameter> parameters;
		private Result result;

		public SetActionFormAction() {
			super(KIND);
		}

		public SetActionFormAction(String actionId, String title, List<Parameter> parameters, Result result) {
			this();
			this.actionId = actionId;
			this.title = title;
			this.parameters = parameters;
			this.result = result;
		}

		public String getActionId() {
			return actionId;
		}

		public String getTitle() {
			return title;
		}

		public List<Parameter> getParameters() {
			return parameters;
		}

		public Result getResult() {
			return result;
		}
	}

	/**
	 * Applies the form: for each parameter a variable name or a literal, and the result variable
	 * ("" for none).
	 */
	public static class EditActionCallOperation extends Operation {
		public static final String KIND = "editActionCall";
		private String actionId;
		private Map<String, String> arguments;
		private String result;

		public EditActionCallOperation() {
			super(KIND);
		}

		public String getActionId() {
			return actionId;
		}

		public Map<String, String> getArguments() {
			return arguments == null ? Map.of() : arguments;
		}

		public String getResult() {
			return result;
		}
	}
}
