package org.robolanes.lanes;

import org.robolanes.robotclass.RobotClassStandaloneSetup;

import com.google.inject.Injector;

/** Registers the sequence language, and the robot-class language its files refer to, without OSGi. */
public class LanesStandaloneSetup extends LanesStandaloneSetupGenerated {

	public static Injector doSetup() {
		return new LanesStandaloneSetup().createInjectorAndDoEMFRegistration();
	}

	@Override
	public Injector createInjectorAndDoEMFRegistration() {
		RobotClassStandaloneSetup.doSetup();
		return super.createInjectorAndDoEMFRegistration();
	}
}
