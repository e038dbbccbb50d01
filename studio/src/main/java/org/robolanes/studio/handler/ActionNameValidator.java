package org.robolanes.studio.handler;

import org.eclipse.glsp.graph.GModelElement;
import org.eclipse.glsp.server.features.directediting.LabelEditValidator;
import org.eclipse.glsp.server.features.directediting.ValidationStatus;
import org.robolanes.edit.SequenceNames;
import org.robolanes.studio.model.LanesModelState;

import com.google.inject.Inject;

/** Says, while the user types a new action name, why it cannot be used. */
public class ActionNameValidator implements LabelEditValidator {

	@Inject
	private LanesModelState state;

	@Override
	public ValidationStatus validate(String label, GModelElement element) {
		String name = label == null ? "" : label.strip();
		String current = element.getId().endsWith(RenameActionHandler.NAME_LABEL_SUFFIX)
				? state.action(element.getId().substring(0, element.getId().length() - RenameActionHandler.NAME_LABEL_SUFFIX.length()))
						.map(a -> a.getName()).orElse(null)
				: null;
		if (name.equals(current)) {
			return ValidationStatus.ok();
		}
		String problem = SequenceNames.problemWith(name, state.document().sequence());
		return problem == null ? ValidationStatus.ok() : ValidationStatus.error(problem);
	}
}
