package org.robolanes.lanes.ide.symbols;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.ide.server.symbol.DocumentSymbolMapper.DocumentSymbolDetailsProvider;
import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.analysis.Types;
import org.robolanes.analysis.Labels;

/** What the outline shows beside a name: a variable's type, an action's call, a sequence's robot class. */
public class LanesSymbolDetails extends DocumentSymbolDetailsProvider {

	@Override
	public String getDetails(EObject object) {
		if (object instanceof Variable variable) {
			return Types.nameOf(variable.getType());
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
