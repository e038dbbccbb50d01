package org.robolanes.library;

import java.util.Map;

import org.eclipse.emf.common.notify.Notification;
import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.EObject;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.emf.ecore.resource.ResourceSet;
import org.eclipse.emf.ecore.resource.impl.ResourceImpl;
import org.robolanes.PrimitiveKind;
import org.robolanes.PrimitiveType;
import org.robolanes.RobolanesFactory;

/**
 * The library of built-in types {@code int}, {@code float}, {@code bool} and {@code string}.
 * <p>
 * Like UML's primitive-type library, the types are model objects in a resource of their own, so a
 * parameter's type is an ordinary reference whichever kind of type it is. The library needs no file:
 * the resource at {@link #LIBRARY_URI} fills itself in memory when loaded, through the factory this
 * class registers for the {@code robolanes} protocol (in OSGi also declared in plugin.xml).
 */
public final class PrimitiveTypes {

	/** The protocol of the library's URI. */
	public static final String PROTOCOL = "robolanes";

	/** Where the primitive types live; fragments are the type names, e.g. {@code robolanes:/primitive-types#int}. */
	public static final URI LIBRARY_URI = URI.createURI(PROTOCOL + ":/primitive-types");

	private PrimitiveTypes() {
	}

	/** Makes the library loadable by every resource set that uses the global factory registry. */
	public static void register() {
		Resource.Factory.Registry.INSTANCE.getProtocolToFactoryMap().putIfAbsent(PROTOCOL, new ResourceFactory());
	}

	/** The library resource of the given resource set, loaded on first use. */
	public static Resource library(ResourceSet resourceSet) {
		Resource existing = resourceSet.getResource(LIBRARY_URI, false);
		if (existing != null) {
			return existing;
		}
		LibraryResource library = new LibraryResource(LIBRARY_URI);
		resourceSet.getResources().add(library);
		library.load(null);
		return library;
	}

	/** The primitive type of the given kind, as seen from the given resource set. */
	public static PrimitiveType get(ResourceSet resourceSet, PrimitiveKind kind) {
		return (PrimitiveType) library(resourceSet).getContents().get(kind.getValue());
	}

	/** Creates library resources; registered for {@link #PROTOCOL}. */
	public static final class ResourceFactory implements Resource.Factory {
		@Override
		public Resource createResource(URI uri) {
			return new LibraryResource(uri);
		}
	}

	/** A resource whose contents are the four primitive types, in {@link PrimitiveKind} order, named by kind. */
	private static final class LibraryResource extends ResourceImpl {

		LibraryResource(URI uri) {
			super(uri);
		}

		@Override
		public void load(Map<?, ?> options) {
			if (isLoaded()) {
				return;
			}
			Notification notification = setLoaded(true);
			for (PrimitiveKind kind : PrimitiveKind.VALUES) {
				PrimitiveType type = RobolanesFactory.eINSTANCE.createPrimitiveType();
				type.setKind(kind);
				type.setName(kind.getLiteral());
				getContents().add(type);
			}
			setModified(false);
			if (notification != null) {
				eNotify(notification);
			}
		}

		@Override
		public String getURIFragment(EObject eObject) {
			return eObject instanceof PrimitiveType type && type.eResource() == this ? type.getName() : super.getURIFragment(eObject);
		}

		@Override
		public EObject getEObject(String uriFragment) {
			for (EObject root : getContents()) {
				if (root instanceof PrimitiveType type && uriFragment.equals(type.getName())) {
					return type;
				}
			}
			return super.getEObject(uriFragment);
		}
	}
}
