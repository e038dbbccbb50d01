package org.robolanes.design.resources;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.resource.IResourceFactory;
import org.eclipse.xtext.resource.IResourceServiceProvider;
import org.robolanes.lanes.LanesStandaloneSetup;

/**
 * Opens {@code .lanes} and {@code .robotclass} files for EMF inside Eclipse (registered in plugin.xml),
 * so that Sirius can load a sequence as a semantic resource. The two Xtext languages have no Eclipse
 * UI bundle yet, which is where Xtext normally registers its resource factories; when one arrives
 * (issue 6: IDE integration), it takes over and this class goes.
 */
public class RoboLanesResourceFactory implements Resource.Factory {

	/** Sets both languages up once, on first use: the sequence language's setup includes the robot-class one. */
	private static final class Languages {
		static {
			LanesStandaloneSetup.doSetup();
		}

		static IResourceFactory factoryFor(URI uri) {
			return IResourceServiceProvider.Registry.INSTANCE.getResourceServiceProvider(uri).get(IResourceFactory.class);
		}
	}

	@Override
	public Resource createResource(URI uri) {
		return Languages.factoryFor(uri).createResource(uri);
	}
}
