package org.robolanes.robotclass.ide.symbols;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.ide.server.symbol.DocumentSymbolMapper.DocumentSymbolDetailsProvider;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Sequence;
import org.robolanes.TypedElement;
import org.robolanes.analysis.Labels;
import org.robolanes.analysis.Types;

/**
 * What the outline shows beside a name: a field's or variable's type, an action's parameters and
 * result, a call as the sequence writes it, a sequence's robot class. Shared by both languages.
 */
public class SymbolDetails extends DocumentSymbolDetailsProvider {

	@Override
	public String getDetails(EObject object) {
		if (object instanceof TypedElement typed) {
			return Types.nameOf(typed.getType());
		}
		if (object instanceof ActionDefinition definition) {
			return Labels.parametersAndResult(definition);
		}
		if (object instanceof Action action) {
			return Labels.qualifiedCall(action);
		}
		if (object instanceof Sequence sequence && sequence.getRobotClass() != null && !sequence.getRobotClass().eIsProxy()) {
			return "for " + sequence.getRobotClass().getName();
		}
		return super.getDetails(object);
	}
}
