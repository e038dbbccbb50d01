package org.robolanes.lanes;

import org.eclipse.xtext.resource.IResourceServiceProvider;
import org.robolanes.lanes.scoping.LanesGlobalScopeProvider;
import org.robolanes.robotclass.RobotClassStandaloneSetup;

import com.google.inject.Injector;

/** Registers the sequence language, and the robot-class language its files refer to, without OSGi. */
public class LanesStandaloneSetup extends LanesStandaloneSetupGenerated {

	public static Injector doSetup() {
		return new LanesStandaloneSetup().createInjectorAndDoEMFRegistration();
	}

	@Override
	public Injector createInjectorAndDoEMFRegistration() {
		// A robot-class language registered before stays: the language server registers its IDE setup,
		// and replacing that with this plain one would leave robot-class files without IDE services.
		if (!IResourceServiceProvider.Registry.INSTANCE.getExtensionToFactoryMap().containsKey(LanesGlobalScopeProvider.ROBOT_CLASS_EXTENSION)) {
			RobotClassStandaloneSetup.doSetup();
		}
		return super.createInjectorAndDoEMFRegistration();
	}
}
