package org.robolanes.robotclass;

import org.eclipse.emf.ecore.EPackage;
import org.robolanes.RobolanesPackage;
import org.robolanes.library.PrimitiveTypes;

import com.google.inject.Injector;

/** Registers the robot-class language, its meta-model and the primitive type library without OSGi. */
public class RobotClassStandaloneSetup extends RobotClassStandaloneSetupGenerated {

	public static Injector doSetup() {
		return new RobotClassStandaloneSetup().createInjectorAndDoEMFRegistration();
	}

	@Override
	public Injector createInjectorAndDoEMFRegistration() {
		// The grammar imports the meta-model by nsURI: it must be registered before the injector exists.
		EPackage.Registry.INSTANCE.putIfAbsent(RobolanesPackage.eNS_URI, RobolanesPackage.eINSTANCE);
		PrimitiveTypes.register();
		return super.createInjectorAndDoEMFRegistration();
	}
}
