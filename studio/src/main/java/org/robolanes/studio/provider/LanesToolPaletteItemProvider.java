package org.robolanes.studio.provider;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.eclipse.glsp.server.actions.TriggerEdgeCreationAction;
import org.eclipse.glsp.server.actions.TriggerNodeCreationAction;
import org.eclipse.glsp.server.features.toolpalette.PaletteItem;
import org.eclipse.glsp.server.features.toolpalette.ToolPaletteItemProvider;
import org.robolanes.ActionDefinition;
import org.robolanes.ResourceComponent;
import org.robolanes.Sequence;
import org.robolanes.edit.Labels;
import org.robolanes.studio.model.LanesModelState;
import org.robolanes.studio.utils.LanesModelTypes;

import com.google.inject.Inject;

/** The palette: the robot class's actions grouped by resource, then the dependency arrow. */
public class LanesToolPaletteItemProvider implements ToolPaletteItemProvider {

	@Inject
	private LanesModelState state;

	@Override
	public List<PaletteItem> getItems(Map<String, String> args) {
		List<PaletteItem> groups = new ArrayList<>();
		Sequence sequence = state.document() == null ? null : state.document().sequence();
		if (sequence != null && sequence.getRobotClass() != null && !sequence.getRobotClass().eIsProxy()) {
			int order = 0;
			for (ResourceComponent resource : sequence.getRobotClass().getResources()) {
				List<PaletteItem> actions = new ArrayList<>();
				for (ActionDefinition definition : resource.getActions()) {
					String type = LanesModelTypes.actionOf(resource.getName(), definition.getName());
					actions.add(new PaletteItem("palette-" + resource.getName() + "-" + definition.getName(), Labels.signature(definition),
							new TriggerNodeCreationAction(type), "symbol-method"));
				}
				groups.add(PaletteItem.createPaletteGroup("palette-" + resource.getName(), resource.getName(), actions, "symbol-class",
						String.format("%03d", order++)));
			}
		}
		groups.add(PaletteItem.createPaletteGroup("palette-dependencies", "Dependencies",
				List.of(new PaletteItem("palette-dependency", "after (dependency)", new TriggerEdgeCreationAction(LanesModelTypes.DEPENDENCY),
						"arrow-right")),
				"arrow-right", "zzz"));
		return groups;
	}
}
