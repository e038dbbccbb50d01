package org.robolanes.robotclass.ide.symbols;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.ide.server.symbol.DocumentSymbolMapper.DocumentSymbolDetailsProvider;
import org.robolanes.ActionDefinition;
import org.robolanes.Field;
import org.robolanes.analysis.Labels;
import org.robolanes.analysis.Types;

/** What the outline shows beside a name: a field's type, an action's parameters and result. */
public class RobotClassSymbolDetails extends DocumentSymbolDetailsProvider {

	@Override
	public String getDetails(EObject object) {
		if (object instanceof Field field) {
			return Types.nameOf(field.getType());
		}
		if (object instanceof ActionDefinition definition) {
			return Labels.parametersAndResult(definition);
		}
		return super.getDetails(object);
	}
}
