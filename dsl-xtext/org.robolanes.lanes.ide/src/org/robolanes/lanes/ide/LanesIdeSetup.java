package org.robolanes.lanes.ide;

import com.google.inject.Guice;
import com.google.inject.Injector;
import org.eclipse.xtext.util.Modules2;
import org.robolanes.lanes.LanesRuntimeModule;
import org.robolanes.lanes.LanesStandaloneSetup;

/**
 * Initialization support for running Xtext languages as language servers.
 */
public class LanesIdeSetup extends LanesStandaloneSetup {

	@Override
	public Injector createInjector() {
		return Guice.createInjector(Modules2.mixin(new LanesRuntimeModule(), new LanesIdeModule()));
	}
}
