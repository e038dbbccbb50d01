package org.robolanes.lanes.ide;

import org.eclipse.xtext.ide.serializer.hooks.IReferenceUpdater;
import org.eclipse.xtext.ide.serializer.impl.PartialSerializer;
import org.eclipse.xtext.ide.serializer.impl.RegionDiffFormatter;
import org.robolanes.lanes.ide.serializer.GroupAwarePartialSerializer;
import org.robolanes.lanes.ide.serializer.IndentingRegionDiffFormatter;
import org.robolanes.lanes.ide.serializer.RemovalTolerantReferenceUpdater;

/**
 * IDE services of the sequence language. The serializer bindings make model edits (the lane
 * diagram's) come back as small, well-indented text changes that leave the rest of the file alone.
 */
public class LanesIdeModule extends AbstractLanesIdeModule {

	public Class<? extends IReferenceUpdater> bindIReferenceUpdater() {
		return RemovalTolerantReferenceUpdater.class;
	}

	public Class<? extends PartialSerializer> bindPartialSerializer() {
		return GroupAwarePartialSerializer.class;
	}

	public Class<? extends RegionDiffFormatter> bindRegionDiffFormatter() {
		return IndentingRegionDiffFormatter.class;
	}
}
