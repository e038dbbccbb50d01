package org.robolanes.lanes.ide.symbols;

import static org.robolanes.RobolanesPackage.Literals.ACTION;
import static org.robolanes.RobolanesPackage.Literals.SEQUENCE;
import static org.robolanes.RobolanesPackage.Literals.VARIABLE;

import java.util.Map;

import org.eclipse.emf.ecore.EClass;
import org.eclipse.lsp4j.SymbolKind;
import org.eclipse.xtext.ide.server.symbol.DocumentSymbolMapper.DocumentSymbolKindProvider;

/** The outline's icons for a sequence: its variables, and its actions as the calls they are. */
public class LanesSymbolKinds extends DocumentSymbolKindProvider {

	private static final Map<EClass, SymbolKind> KINDS = Map.of(SEQUENCE, SymbolKind.Module, VARIABLE, SymbolKind.Variable,
			ACTION, SymbolKind.Function);

	@Override
	protected SymbolKind getSymbolKind(EClass type) {
		return KINDS.getOrDefault(type, super.getSymbolKind(type));
	}
}
