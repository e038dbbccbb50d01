package org.robolanes.robotclass.ide;

import com.google.inject.Guice;
import com.google.inject.Injector;
import org.eclipse.xtext.util.Modules2;
import org.robolanes.robotclass.RobotClassRuntimeModule;
import org.robolanes.robotclass.RobotClassStandaloneSetup;

/**
 * Initialization support for running Xtext languages as language servers.
 */
public class RobotClassIdeSetup extends RobotClassStandaloneSetup {

	@Override
	public Injector createInjector() {
		return Guice.createInjector(Modules2.mixin(new RobotClassRuntimeModule(), new RobotClassIdeModule()));
	}
}
